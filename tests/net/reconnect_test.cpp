// Reconnect with backoff: doubling to the cap, the window, the reset on a connection.
#include "gaitswarm/net/reconnect.hpp"

#include <gtest/gtest.h>

namespace gaitswarm::net {
namespace {

using std::chrono::milliseconds;

TEST(Reconnect, BackoffDoublesUpToTheCapAndResetsOnAConnection) {
  asio::io_context io;
  Reconnect r(io, milliseconds(500));
  r.open_window(60.0);
  std::vector<milliseconds> waits;
  for (int i = 0; i < 6; ++i) {
    waits.push_back(r.next_backoff());
    ASSERT_TRUE(r.schedule([] {}));
  }
  EXPECT_EQ(waits, (std::vector<milliseconds>{milliseconds(50), milliseconds(100), milliseconds(200), milliseconds(400),
                                              milliseconds(500), milliseconds(500)}));
  r.connected();
  EXPECT_EQ(r.next_backoff(), Reconnect::kFirstBackoff);
  r.cancel();
}

TEST(Reconnect, TheAttemptRunsAfterTheBackoffAndNotAfterACancel) {
  asio::io_context io;
  Reconnect r(io, milliseconds(1000));
  r.open_window(60.0);
  int attempts = 0;
  const auto t0 = Reconnect::Clock::now();
  ASSERT_TRUE(r.schedule([&] { ++attempts; }));
  io.run();
  EXPECT_EQ(attempts, 1);
  EXPECT_GE(Reconnect::Clock::now() - t0, Reconnect::kFirstBackoff);
  io.restart();
  ASSERT_TRUE(r.schedule([&] { ++attempts; }));
  r.cancel();
  io.run();
  EXPECT_EQ(attempts, 1);
}

TEST(Reconnect, NothingIsScheduledOnceTheWindowHasPassed) {
  asio::io_context io;
  Reconnect r(io, milliseconds(1000));
  r.open_window(-1.0);  // a window that ended a second ago
  int attempts = 0;
  EXPECT_FALSE(r.schedule([&] { ++attempts; }));
  io.run();
  EXPECT_EQ(attempts, 0);
}

}  // namespace
}  // namespace gaitswarm::net
