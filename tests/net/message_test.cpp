#include "gaitswarm/net/message.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "gaitswarm/net/auth.hpp"

namespace gaitswarm::net {
namespace {

using nlohmann::json;

template <class M>
M round_trip(const M& m) {
  const std::string text = encode_envelope(make_envelope("run-1", m));
  Envelope e;
  std::string detail;
  EXPECT_FALSE(decode_envelope(text, "run-1", e, &detail)) << detail;
  M out;
  EXPECT_FALSE(decode(e, out, &detail)) << detail;
  return out;
}

std::error_code decode_text(const std::string& text, std::string_view run = "run-1") {
  Envelope e;
  return decode_envelope(text, run, e);
}

TEST(Message, ReportRoundTrip) {
  Report r;
  r.iteration = 42;
  r.particle = 3;
  r.position = {0.25, -1.5, 3.0};
  r.cost = -12.75;
  r.metrics = {{"distance", 1.5}, {"falls", 0.0}};
  r.eval_seconds = 0.125;
  r.state = {{"v", {1.0, 2.0, 3.0}}};
  const Report o = round_trip(r);
  EXPECT_EQ(o.iteration, 42U);
  EXPECT_EQ(o.particle, 3);
  EXPECT_EQ(o.position, r.position);
  EXPECT_DOUBLE_EQ(o.cost, -12.75);
  EXPECT_EQ(o.metrics, r.metrics);
  EXPECT_EQ(o.state, r.state);
}

TEST(Message, PoolLbestGbestParamsRoundTrip) {
  Pool p{7, {{{1.0, 2.0}, 3.0}, {{4.0, 5.0}, -6.0}}};
  const Pool po = round_trip(p);
  ASSERT_EQ(po.members.size(), 2U);
  EXPECT_EQ(po.members[1].position, (std::vector<double>{4.0, 5.0}));
  EXPECT_DOUBLE_EQ(po.members[1].cost, -6.0);

  const Lbest lo = round_trip(Lbest{3, 2, {{0.5}, 9.0}, 1000});
  EXPECT_EQ(lo.exchange, 3U);
  EXPECT_EQ(lo.group, 2);
  EXPECT_EQ(lo.evaluations, 1000U);

  const Gbest go = round_trip(Gbest{4, 1, {{0.1, 0.2}, 1.0}});
  EXPECT_EQ(go.source_group, 1);
  EXPECT_EQ(go.best.position.size(), 2U);

  Params pa;
  pa.config = {{"a", 1}};
  pa.group = 1;
  pa.particle = 5;
  pa.seed = 0xFFFFFFFFFFFFFFFFULL;
  const Params pao = round_trip(pa);
  EXPECT_EQ(pao.seed, pa.seed);
  EXPECT_TRUE(pao.state.is_null());
  EXPECT_EQ(pao.config, pa.config);
}

TEST(Message, HandshakeMessagesValidateNonceLengthAndRole) {
  const std::string nonce = to_hex(random_bytes(kNonceSize));
  EXPECT_EQ(round_trip(Hello{"swap", 2, nonce}).group, 2);
  std::string detail;
  Hello h;
  EXPECT_EQ(from_body(json{{"role", "swap"}, {"group", 0}, {"nonce", "abcd"}}, h, &detail), Errc::bad_field);
  EXPECT_EQ(from_body(json{{"role", "evil"}, {"group", -1}, {"nonce", nonce}}, h, &detail), Errc::bad_field);
  EXPECT_EQ(from_body(json{{"role", "agent"}, {"group", 3}, {"nonce", nonce}}, h, &detail), Errc::bad_field);
  EXPECT_EQ(from_body(json{{"role", "swap"}, {"group", 0}, {"nonce", std::string(64, 'g')}}, h, &detail),
            Errc::bad_field);
}

TEST(Message, EnvelopeErrors) {
  EXPECT_EQ(decode_text("{not json"), Errc::bad_json);
  EXPECT_EQ(decode_text(R"({"v":1,"run":"run-1","type":"stop"})"), Errc::bad_envelope);
  EXPECT_EQ(decode_text(R"({"v":1,"run":"run-1","type":"stop","body":{},"x":1})"), Errc::bad_envelope);
  EXPECT_EQ(decode_text(R"({"v":"1","run":"run-1","type":"stop","body":{}})"), Errc::bad_envelope);
  EXPECT_EQ(decode_text(R"({"v":2,"run":"run-1","type":"stop","body":{}})"), Errc::wrong_version);
  EXPECT_EQ(decode_text(R"({"v":1,"run":"run-2","type":"stop","body":{}})"), Errc::wrong_run_id);
  EXPECT_EQ(decode_text(R"({"v":1,"run":"run-1","type":"launch","body":{}})"), Errc::unknown_type);
  EXPECT_FALSE(decode_text(R"({"v":1,"run":"anything","type":"stop","body":{}})", ""));
  EXPECT_EQ(decode_text(R"([1,2,3])"), Errc::bad_envelope);
}

TEST(Message, BodyStrictness) {
  auto body_err = [](const json& body) {
    Report r;
    std::string detail;
    const auto ec = from_body(body, r, &detail);
    EXPECT_FALSE(!ec || detail.empty());
    return ec;
  };
  json ok = {{"iteration", 1}, {"particle", 0}, {"position", json::array({1.0})}, {"cost", 2.0}, {"evaluated", true},
             {"metrics", json::object()}, {"eval_seconds", 0.0}, {"state", json::object()}};
  Report r;
  std::string why;
  EXPECT_FALSE(from_body(ok, r, &why)) << why << " in " << ok.dump();

  json missing = ok;
  missing.erase("cost");
  EXPECT_EQ(body_err(missing), Errc::bad_field);
  json extra = ok;
  extra["bonus"] = 1;
  EXPECT_EQ(body_err(extra), Errc::bad_field);
  json wrong_type = ok;
  wrong_type["cost"] = "high";
  EXPECT_EQ(body_err(wrong_type), Errc::bad_field);
  json negative_iter = ok;
  negative_iter["iteration"] = -1;
  EXPECT_EQ(body_err(negative_iter), Errc::bad_field);
  json empty_pos = ok;
  empty_pos["position"] = json::array();
  EXPECT_EQ(body_err(empty_pos), Errc::bad_field);
  json bad_elem = ok;
  bad_elem["position"] = {1.0, "x"};
  EXPECT_EQ(body_err(bad_elem), Errc::bad_field);
  json bad_state = ok;
  bad_state["state"] = 5;
  EXPECT_EQ(body_err(bad_state), Errc::bad_field);
}

TEST(Message, NonFiniteFitnessIsRejected) {
  // JSON has no NaN/inf literal and an overflowing literal does not parse: both are bad_json.
  const std::string inf_fitness =
      R"({"v":1,"run":"run-1","type":"lbest","body":{"exchange":0,"group":0,)"
      R"("best":{"position":[1.0],"cost":1e400},"evaluations":1}})";
  EXPECT_EQ(decode_text(inf_fitness), Errc::bad_json);
  // A non-finite value that reaches a body decoder (e.g. from CBOR later) is non_finite.
  Lbest l;
  EXPECT_EQ(from_body(json{{"exchange", 0}, {"group", 0},
                           {"best", {{"position", json::array({1.0})},
                                     {"cost", std::numeric_limits<double>::quiet_NaN()}, {"origin", 0}}},
                           {"evaluations", 1}},
                      l, nullptr),
            Errc::non_finite);
  EXPECT_EQ(decode_text(R"({"v":1,"run":"run-1","type":"lbest","body":{"fitness":NaN}})"), Errc::bad_json);
  Report r;
  EXPECT_EQ(from_body(json{{"iteration", 1}, {"particle", 0}, {"position", json::array({1.0})}, {"cost", 1.0}, {"evaluated", true},
                           {"metrics", {{"m", std::numeric_limits<double>::infinity()}}}, {"eval_seconds", 0.0}, {"state", json::object()}},
                      r, nullptr),
            Errc::non_finite);
}

TEST(Message, NullCostOnlyWhereNothingWasEvaluated) {
  const json report = {{"iteration", 0}, {"particle", 1}, {"position", {1.0, 2.0}}, {"cost", nullptr},
                       {"evaluated", false}, {"metrics", json::object()}, {"eval_seconds", 0.0}, {"state", json::object()}};
  Report r;
  std::string detail;
  // A first evaluation given up: not evaluated, no cost yet (+inf), and it round-trips as null.
  ASSERT_FALSE(from_body(report, r, &detail)) << detail;
  EXPECT_EQ(r.cost, std::numeric_limits<double>::infinity());
  json back;
  to_json(back, r);
  EXPECT_TRUE(back.at("cost").is_null());
  json evaluated = report;
  evaluated["evaluated"] = true;  // an evaluated report must carry its cost
  EXPECT_EQ(from_body(evaluated, r, &detail), Errc::bad_field);
  EXPECT_NE(detail.find("field \"cost\" must be a number"), std::string::npos) << detail;
  json nan = report;
  nan["cost"] = std::numeric_limits<double>::quiet_NaN();  // still no way in for NaN
  EXPECT_EQ(from_body(nan, r, &detail), Errc::non_finite);

  // A pool entry without a point is {"position": [], "cost": null}; every other needs both.
  const json empty = {{"position", json::array()}, {"cost", nullptr}, {"origin", -1}};
  PoolEntry e;
  ASSERT_FALSE(from_body(empty, e, &detail)) << detail;
  EXPECT_TRUE(e.position.empty());
  EXPECT_EQ(e.cost, std::numeric_limits<double>::infinity());
  EXPECT_EQ(from_body(json{{"position", {1.0}}, {"cost", nullptr}, {"origin", -1}}, e, &detail), Errc::bad_field);
  EXPECT_EQ(from_body(json{{"position", json::array()}, {"cost", 1.0}, {"origin", -1}}, e, &detail), Errc::bad_field);
  Pool p;
  ASSERT_FALSE(from_body(json{{"iteration", 1},
                              {"members", {empty, {{"position", {1.0, 2.0}}, {"cost", 0.5}, {"origin", 1}},
                                           {{"position", {3.0, 4.0}}, {"cost", 0.25}, {"origin", 2}}}}},
                         p, &detail))
      << detail;
  ASSERT_EQ(p.members.size(), 3U);
  Lbest l;
  EXPECT_FALSE(from_body(json{{"exchange", 1}, {"group", 0}, {"best", empty}, {"evaluations", 0}}, l, &detail)) << detail;
}

TEST(Message, PoolMembersMustShareDimension) {
  Pool p;
  std::string detail;
  EXPECT_EQ(from_body(json{{"iteration", 0},
                           {"members", {{{"position", json::array({1.0})}, {"cost", 0.0}, {"origin", -1}},
                                        {{"position", {1.0, 2.0}}, {"cost", 0.0}, {"origin", -1}}}}},
                      p, &detail),
            Errc::bad_field);
  EXPECT_EQ(from_body(json{{"iteration", 0}, {"members", json::array()}}, p, &detail), Errc::bad_field);
}

TEST(Message, DecodeChecksType) {
  Envelope e = make_envelope("r", Stop{"done"});
  Report r;
  EXPECT_EQ(decode(e, r), Errc::unexpected_message);
}

}  // namespace
}  // namespace gaitswarm::net
