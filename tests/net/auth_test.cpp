#include "gaitswarm/net/auth.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "gaitswarm/common/error.hpp"
#include "support/temp_dir.hpp"

namespace gaitswarm::net {
namespace {

TEST(Auth, HmacSha256MatchesRfc4231Case2) {
  const Mac m = hmac_sha256("Jefe", "what do ya want for nothing?");
  EXPECT_EQ(to_hex(as_view(m)), "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Auth, HexRoundTripAndRejectsGarbage) {
  const std::string raw("\x00\x01\xfe\xff", 4);
  EXPECT_EQ(to_hex(raw), "0001feff");
  EXPECT_EQ(from_hex("0001FEff"), raw);
  EXPECT_FALSE(from_hex("abc"));
  EXPECT_FALSE(from_hex("zz"));
}

TEST(Auth, ConstantTimeEqual) {
  EXPECT_TRUE(constant_time_equal("abcdef", "abcdef"));
  EXPECT_FALSE(constant_time_equal("abcdef", "abcdeg"));
  EXPECT_FALSE(constant_time_equal("abc", "abcd"));
  EXPECT_TRUE(constant_time_equal("", ""));
}

TEST(Auth, RandomBytesDiffer) {
  const auto a = random_bytes(kNonceSize);
  const auto b = random_bytes(kNonceSize);
  EXPECT_EQ(a.size(), kNonceSize);
  EXPECT_NE(a, b);
}

TEST(Auth, TokenTooShortThrows) {
  EXPECT_THROW(Token("short"), ConfigError);
  EXPECT_NO_THROW(Token(std::string(kMinTokenSize, 'k')));
}

TEST(Auth, TokenFromFileStripsNewlineAndFileWinsOverEnvironment) {
  const test::TempDir dir("token");
  const auto file = dir / "token";
  std::ofstream(file) << "0123456789abcdef-secret\n";
  ::setenv("GAITSWARM_TOKEN", "environment-token-value", 1);
  EXPECT_EQ(Token::load(file).secret(), "0123456789abcdef-secret");
  EXPECT_EQ(Token::load(std::nullopt).secret(), "environment-token-value");
  ::unsetenv("GAITSWARM_TOKEN");
  EXPECT_THROW(Token::load(std::nullopt), ConfigError);
  EXPECT_THROW(Token::load(dir / "missing"), ConfigError);
}

TEST(Auth, ProofsDependOnEveryInputAndDirection) {
  const Token t("a-very-secret-token");
  const Token other("another-secret-token");
  const auto base = handshake::server_proof(t, "run", "nc", "ns");
  EXPECT_EQ(base, handshake::server_proof(t, "run", "nc", "ns"));
  EXPECT_NE(base, handshake::server_proof(other, "run", "nc", "ns"));
  EXPECT_NE(base, handshake::server_proof(t, "run2", "nc", "ns"));
  EXPECT_NE(base, handshake::server_proof(t, "run", "ns", "nc"));
  EXPECT_NE(base, handshake::client_proof(t, "run", "", -1, "nc", "ns"));
  EXPECT_NE(handshake::client_proof(t, "run", "swap", 0, "nc", "ns"),
            handshake::client_proof(t, "run", "swap", 1, "nc", "ns"));
  const auto k = handshake::derive_keys(t, "nc", "ns");
  EXPECT_NE(k.client_to_server, k.server_to_client);
}

TEST(Auth, SealerDetectsTamperReplayAndReorder) {
  FrameSealer tx("key-key-key-key-key"), rx("key-key-key-key-key");
  std::string a = "first", b = "second";
  tx.seal(a);
  tx.seal(b);
  EXPECT_EQ(a.size(), 5 + kMacSize);

  std::string reordered = b;
  EXPECT_FALSE(rx.open(reordered));  // b carries sequence 1, receiver expects 0
  std::string tampered = a;
  tampered[0] = 'F';
  EXPECT_FALSE(rx.open(tampered));
  std::string ok = a;
  ASSERT_TRUE(rx.open(ok));
  EXPECT_EQ(ok, "first");
  std::string replay = a;
  EXPECT_FALSE(rx.open(replay));  // sequence 0 again
  std::string tiny = "x";
  EXPECT_FALSE(rx.open(tiny));
  ASSERT_TRUE(rx.open(b));
  EXPECT_EQ(b, "second");

  FrameSealer wrong_key("other-key-other-key");
  std::string skip = "x", c = "third";
  wrong_key.seal(skip);
  wrong_key.seal(skip);
  wrong_key.seal(c);  // right sequence number (2), wrong key
  EXPECT_FALSE(rx.open(c));
}

}  // namespace
}  // namespace gaitswarm::net
