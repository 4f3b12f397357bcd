// The pieces of the straggler deadline that can be checked without processes: the config key
// and the `takeover` message (the behaviour is in tests/integration/fault_test.cpp).
#include <gtest/gtest.h>

#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/common/error.hpp"
#include "gaitswarm/net/message.hpp"

namespace gaitswarm {
namespace {

nlohmann::json base() {
  return {{"algorithm", "pclpso"}, {"objective", {{"function", "sphere"}, {"dimension", 3}}}, {"max_evaluations", 100}};
}

TEST(StragglerDeadline, DefaultIsAutomaticAndBoundsAreChecked) {
  EXPECT_EQ(problem::parse_train_config(base(), "t").distributed.straggler_deadline_s, 0.0);
  auto j = base();
  j["distributed"] = {{"straggler_deadline_s", 2.5}};
  EXPECT_EQ(problem::parse_train_config(j, "t").distributed.straggler_deadline_s, 2.5);
  for (double bad : {-1.0, 86401.0}) {
    j["distributed"] = {{"straggler_deadline_s", bad}};
    try {
      problem::parse_train_config(j, "cfg.json");
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("straggler_deadline_s"), std::string::npos) << e.what();
    }
  }
}

net::Takeover takeover(std::uint64_t iteration) {
  net::Takeover t;
  t.iteration = iteration;
  t.particle = 2;
  t.seed = 12345678901234ULL;
  if (iteration > 0) {
    t.state = {{"slot", 2}};
    t.pool = {{{1.0, 2.0}, 3.5, 4}, {{0.5, -1.0}, 1.25, -1}};
  }
  return t;
}

std::error_code round_trip(const net::Takeover& t, net::Takeover& out, std::string* detail = nullptr) {
  const auto e = net::make_envelope("run-1", t);
  net::Envelope back;
  if (auto ec = net::decode_envelope(net::encode_envelope(e), "run-1", back, detail)) return ec;
  return net::decode(back, out, detail);
}

TEST(TakeoverMessage, RoundTripsAtIterationZeroAndLater) {
  for (std::uint64_t it : {0U, 7U}) {
    net::Takeover out;
    std::string detail;
    ASSERT_FALSE(round_trip(takeover(it), out, &detail)) << detail;
    EXPECT_EQ(out.iteration, it);
    EXPECT_EQ(out.particle, 2);
    EXPECT_EQ(out.seed, 12345678901234ULL);
    EXPECT_EQ(out.state.is_null(), it == 0);
    ASSERT_EQ(out.pool.size(), it == 0 ? 0U : 2U);
    if (it > 0) {
      EXPECT_EQ(out.pool[1].cost, 1.25);
      EXPECT_EQ(out.pool[0].origin, 4);
    }
  }
}

TEST(TakeoverMessage, StateAndPoolMustMatchTheIteration) {
  net::Takeover out;
  auto t = takeover(0);
  t.state = {{"slot", 2}};  // a state at iteration 0
  EXPECT_EQ(round_trip(t, out), net::Errc::bad_field);
  t = takeover(3);
  t.state = nullptr;  // no state later
  EXPECT_EQ(round_trip(t, out), net::Errc::bad_field);
  t = takeover(3);
  t.pool.clear();  // no pool later
  EXPECT_EQ(round_trip(t, out), net::Errc::bad_field);
  t = takeover(3);
  t.pool[1].position = {1.0};  // mixed dimensions
  EXPECT_EQ(round_trip(t, out), net::Errc::bad_field);
  t = takeover(3);
  t.particle = -1;
  EXPECT_EQ(round_trip(t, out), net::Errc::bad_field);
  nlohmann::json body;
  to_json(body, takeover(3));
  body["extra"] = 1;
  EXPECT_EQ(net::from_body(body, out, nullptr), net::Errc::bad_field);
}

}  // namespace
}  // namespace gaitswarm
