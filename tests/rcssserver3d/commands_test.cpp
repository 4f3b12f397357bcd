// `gaitswarm probe`, `walk` and `eval` against a fresh real rcssserver3d in the training profile
// (each test its own server on free ports, 127.0.0.1 only). Label: rcssserver3d.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/rcssserver3d.hpp"

namespace {

using nlohmann::json;
using RealServerCommand = gaitswarm::test::RealServerTest;

std::vector<std::string> server_args(const gaitswarm::test::RealServer& s) {
  return {"--host", "127.0.0.1", "--port", std::to_string(s.agent_port()), "--monitor-port",
          std::to_string(s.monitor_port())};
}

std::string external(const gaitswarm::test::RealServer& s) {
  return "external 127.0.0.1:" + std::to_string(s.agent_port());
}

TEST_F(RealServerCommand, ProbeFindsGroundTruthInEverySeeFrame) {
  auto server = start_server();
  ASSERT_TRUE(server->ok()) << server->log();
  auto args = server_args(*server);
  args.insert(args.begin(), "probe");
  args.insert(args.end(), {"--cycles", "200"});
  const int rc = run_gaitswarm("probe", args, std::chrono::seconds(60));
  const std::string text = out("probe");
  ASSERT_EQ(rc, 0) << text << err("probe") << server->log();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(summary: (\d+) frames, (\d+) with See)"))) << text;
  EXPECT_EQ(std::stoi(m[1]), 200) << text;
  const int see = std::stoi(m[2]);
  EXPECT_GE(see, 66) << "vision every third cycle: " << text;  // 200 / 3
  EXPECT_LE(see, 68) << text;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(ground truth \(mypos, myorien\) in (\d+) of (\d+) See frames)")))
      << text;
  EXPECT_EQ(std::stoi(m[2]), see) << text;
  EXPECT_EQ(std::stoi(m[1]), see) << "ground truth missing from some See frames: " << text;
  EXPECT_EQ(text.find("not the training profile"), std::string::npos) << text;
  EXPECT_NE(text.find("sync mode"), std::string::npos) << text;
  std::printf("probe: %s of %s See frames with ground truth in 200 frames\n", m[1].str().c_str(), m[2].str().c_str());
}

TEST_F(RealServerCommand, WalkCoversThreeMetresWithoutFalling) {
  auto server = start_server();
  ASSERT_TRUE(server->ok()) << server->log();
  auto args = server_args(*server);
  args.insert(args.begin(), "walk");
  args.insert(args.end(), {"--distance", "3", "--json", (dir_ / "walk.json").string()});
  const int rc = run_gaitswarm("walk", args);
  const std::string result = gaitswarm::test::slurp(dir_ / "walk.json");
  ASSERT_NE(rc, 4) << "the robot fell: " << result << "\n" << out("walk");
  ASSERT_EQ(rc, 0) << out("walk") << err("walk") << server->log();
  const json j = json::parse(result, nullptr, false);
  ASSERT_TRUE(j.is_object()) << result;
  EXPECT_FALSE(j.at("fell").get<bool>()) << result;
  EXPECT_GE(j.at("distance_m").get<double>(), 3.0) << result;
  EXPECT_GT(j.at("speed_mps").get<double>(), 0.2) << result;
  EXPECT_EQ(j.at("physics").get<std::string>(), external(*server)) << result;
  std::printf("walk: %s\n", j.dump().c_str());
}

TEST_F(RealServerCommand, EvalStraightRunsTwoTrialsWithoutErrors) {
  auto server = start_server();
  ASSERT_TRUE(server->ok()) << server->log();
  auto args = server_args(*server);
  args.insert(args.begin(), "eval");
  args.insert(args.end(), {"--protocol", "straight", "--trials", "2", "--distance", "3", "--json",
                           (dir_ / "eval.json").string()});
  const int rc = run_gaitswarm("eval", args);
  ASSERT_EQ(rc, 0) << out("eval") << err("eval") << server->log();
  const std::string result = gaitswarm::test::slurp(dir_ / "eval.json");
  const json j = json::parse(result, nullptr, false);
  ASSERT_TRUE(j.is_object()) << result;
  EXPECT_EQ(j.at("protocol").get<std::string>(), "straight") << result;
  EXPECT_EQ(j.at("trials").get<int>(), 2) << result;
  EXPECT_EQ(j.at("errors").get<int>(), 0) << result << "\n" << err("eval");
  EXPECT_EQ(j.at("finished").get<int>() + j.at("falls").get<int>(), 2) << "every trial ends, one way or the other: " << result;
  EXPECT_DOUBLE_EQ(j.at("distance_m").get<double>(), 3.0) << result;
  EXPECT_EQ(j.at("physics").get<std::string>(), external(*server)) << result;
  std::printf("eval: %s\n", j.dump().c_str());
}

}  // namespace
