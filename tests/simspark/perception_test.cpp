// Perception decoding and formatting against frames recorded from rcssserver3d 0.7.3.
#include "gaitswarm/simspark/perception.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simspark/fixtures.hpp"

namespace gaitswarm::simspark {
namespace {

namespace fx = testing;
using nao::Joint;
constexpr double kDeg = std::numbers::pi / 180.0;

Perception decode(const std::string& frame) {
  auto p = parse_perception(frame);
  EXPECT_TRUE(p.has_value()) << p.error().to_string() << " in " << frame.substr(0, 120);
  return p ? *p : Perception{};
}

// Every recv frame of every fixture: decode, then format gives back the identical bytes.
TEST(PerceptionRoundTrip, EveryRecordedFrameIsReproducedByteExact) {
  SexpDocument doc;
  Perception p;
  std::size_t frames = 0;
  auto check = [&](const std::string& frame, const std::string& where) {
    const Status s = decode_perception(frame, p, doc);
    ASSERT_FALSE(s) << where << ": " << s.to_string();
    if (frame.find("nan") != std::string::npos) {  // vision_nan_line.txt: see DropsOnlyTheNanLine
      EXPECT_EQ(p.dropped, 1) << where;
      return;
    }
    EXPECT_EQ(p.dropped, 0) << where;
    const std::string again = format_perception(p);
    ASSERT_EQ(again, frame) << where;
    ++frames;
  };
  for (const auto& file : fx::message_files()) {
    const auto lines = fx::message_frames(file);
    for (std::size_t i = 0; i < lines.size(); ++i)
      check(lines[i], file.filename().string() + " line " + std::to_string(i + 1));
  }
  for (const auto& file : fx::trace_files()) {
    for (const auto& r : fx::trace(file))
      if (r.recv) check(*r.recv, file.filename().string() + " cycle " + std::to_string(r.cycle));
  }
  EXPECT_GT(frames, 8000u);  // 19 traces of 305..555 frames plus the message files
}

TEST(PerceptionDecode, StandingWithSeeHasGroundTruthAndUnits) {
  const auto p = decode(fx::messages("standing_with_see.txt").at(0));
  ASSERT_TRUE(p.time);
  EXPECT_DOUBLE_EQ(*p.time, 37.06);
  EXPECT_EQ(p.game.play_mode, "BeforeKickOff");
  EXPECT_EQ(parse_play_mode(p.game.play_mode), PlayMode::BeforeKickOff);
  EXPECT_FALSE(p.game.unum);
  ASSERT_TRUE(p.acc);
  EXPECT_NEAR(p.acc->z(), 9.81, 1e-12);
  EXPECT_EQ(p.joint_count(), 22);
  ASSERT_TRUE(p.foot(FootSensor::RightFoot));
  ASSERT_TRUE(p.foot(FootSensor::LeftFoot));
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::LeftFoot)->force.z(), 22.59);
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::RightFoot)->center.y(), -0.01);
  EXPECT_FALSE(p.foot(FootSensor::RightToe));
  ASSERT_TRUE(p.see);
  ASSERT_TRUE(p.see->mypos);
  EXPECT_DOUBLE_EQ(p.see->mypos->x(), -3.0);
  EXPECT_DOUBLE_EQ(p.see->mypos->y(), 0.0);
  EXPECT_DOUBLE_EQ(p.see->mypos->z(), 0.54);
  ASSERT_TRUE(p.see->myorien);
  EXPECT_TRUE(std::signbit(*p.see->myorien));  // "-0.00" kept as negative zero
  const Polar* g2r = p.see->find(Landmark::G2R);
  ASSERT_NE(g2r, nullptr);
  EXPECT_DOUBLE_EQ(g2r->distance, 18.04);
  EXPECT_NEAR(g2r->azimuth, -3.62 * kDeg, 1e-12);
  EXPECT_NEAR(g2r->elevation, 0.53 * kDeg, 1e-12);
  EXPECT_EQ(p.see->find(Landmark::F1L), nullptr);
  EXPECT_EQ(p.see->lines.size(), 17u);
  // Own lower arms seen as a player entry of its own team.
  const SeenPlayer* self = nullptr;
  for (const auto& o : p.see->objects)
    if (const auto* pl = std::get_if<SeenPlayer>(&o)) self = pl;
  ASSERT_NE(self, nullptr);
  EXPECT_EQ(self->team, "ref");
  EXPECT_EQ(self->id, 1);
  EXPECT_EQ(self->part_count, 2);
  ASSERT_NE(self->find(BodyPart::LLowerArm), nullptr);
  EXPECT_NEAR(self->find(BodyPart::LLowerArm)->azimuth, 33.18 * kDeg, 1e-12);
  EXPECT_EQ(self->find(BodyPart::Head), nullptr);
}

TEST(PerceptionDecode, StandIdleSettlesTo2259NewtonPerFootAndOneG) {
  const auto records = fx::named_trace("stand_idle");
  int checked = 0;
  for (const auto& r : records) {
    if (!r.recv || r.cycle < 23) continue;
    const auto p = decode(*r.recv);
    ASSERT_TRUE(p.acc && p.foot(FootSensor::LeftFoot) && p.foot(FootSensor::RightFoot)) << r.cycle;
    EXPECT_DOUBLE_EQ(p.foot(FootSensor::LeftFoot)->force.z(), 22.59) << r.cycle;
    EXPECT_DOUBLE_EQ(p.foot(FootSensor::RightFoot)->force.z(), 22.59) << r.cycle;
    EXPECT_NEAR((*p.acc - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-12) << r.cycle;
    EXPECT_NEAR(tilt_from_acc(*p.acc), 0.0, 1e-12);
    if (p.see) {
      ASSERT_TRUE(p.see->mypos);
      EXPECT_NEAR((*p.see->mypos - Eigen::Vector3d(-3.0, 0.0, 0.54)).norm(), 0.0, 1e-12);
    }
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(PerceptionDecode, JointCountsPerRobotType) {
  for (int type = 1; type <= 4; ++type) {
    const auto frames = fx::messages("robot_type" + std::to_string(type) + ".txt");
    ASSERT_FALSE(frames.empty());
    for (const auto& f : frames) {
      const auto p = decode(f);
      EXPECT_EQ(p.joint_count(), type == 4 ? 24 : 22) << "type " << type;
      EXPECT_EQ(p.has_joint(Joint::LToePitch), type == 4);
      EXPECT_EQ(p.has_joint(Joint::RToePitch), type == 4);
    }
  }
  // Standing type 4: FRP lf/rf 16.51 N plus lf1/rf1 6.09 N (fixtures README section 3).
  const auto records = fx::named_trace("stand_idle_type4");
  const auto p = decode(*records.back().recv);
  ASSERT_TRUE(p.foot(FootSensor::LeftToe) && p.foot(FootSensor::RightToe));
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::LeftFoot)->force.z(), 16.51);
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::RightFoot)->force.z(), 16.51);
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::LeftToe)->force.z(), 6.09);
  EXPECT_DOUBLE_EQ(p.foot(FootSensor::RightToe)->force.z(), 6.09);
}

TEST(PerceptionDecode, UniformAndTeamOnlyInSecondFrameAfterInit) {
  const auto frames = fx::messages("after_init.txt");
  ASSERT_EQ(frames.size(), 4u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto p = decode(frames[i]);
    EXPECT_EQ(p.game.unum.has_value(), i == 1) << i;
    EXPECT_EQ(p.game.team.has_value(), i == 1) << i;
    if (i == 1) {
      EXPECT_EQ(*p.game.unum, 1);
      EXPECT_EQ(*p.game.team, TeamSide::Left);
      EXPECT_DOUBLE_EQ(p.acc->z(), 29.42);
    }
  }
  // Same in every trace: only cycle 2 (second frame after the init reply) carries the uniform.
  for (const auto& r : fx::named_trace("fall_forward")) {
    if (!r.recv) continue;
    EXPECT_EQ(decode(*r.recv).game.unum.has_value(), r.cycle == 2) << r.cycle;
  }
}

TEST(PerceptionDecode, HearSelfAndOthersWithDirections) {
  const auto frames = fx::messages("hear_others.txt");
  std::vector<Heard> heard;
  for (const auto& f : frames)
    for (const auto& h : decode(f).heard) heard.push_back(h);
  ASSERT_EQ(heard.size(), 3u);
  int self = 0;
  for (const auto& h : heard) {
    ASSERT_TRUE(h.team);
    EXPECT_EQ(*h.team, "ref");
    EXPECT_EQ(h.message, "hello");
    EXPECT_DOUBLE_EQ(h.game_time, 0.0);
    if (h.self) ++self;
  }
  EXPECT_EQ(self, 1);
  bool saw_mate = false;
  bool saw_opp = false;
  for (const auto& h : heard) {
    if (h.self) continue;
    if (std::abs(h.direction - (-135.0 * kDeg)) < 1e-12) saw_mate = true;
    if (std::abs(h.direction - 8.13 * kDeg) < 1e-12) saw_opp = true;
  }
  EXPECT_TRUE(saw_mate);
  EXPECT_TRUE(saw_opp);
}

TEST(PerceptionDecode, TrainerMoveGivesMyorien135AndFrozenRobot) {
  const auto records = fx::named_trace("trainer_move");
  int seen = 0;
  for (const auto& r : records) {
    if (!r.recv || r.cycle < 157 || r.cycle > 178) continue;
    const auto p = decode(*r.recv);
    EXPECT_FALSE(p.foot(FootSensor::LeftFoot)) << r.cycle;
    EXPECT_FALSE(p.foot(FootSensor::RightFoot)) << r.cycle;
    EXPECT_NEAR((*p.acc - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-12);
    if (!p.see) continue;
    ASSERT_TRUE(p.see->myorien && p.see->mypos);
    EXPECT_NEAR(*p.see->myorien, 135.0 * kDeg, 1e-12) << r.cycle;
    EXPECT_NEAR((*p.see->mypos - Eigen::Vector3d(-3.0, 2.0, 0.55)).norm(), 0.0, 1e-12);
    ++seen;
  }
  EXPECT_GE(seen, 6);
}

TEST(PerceptionDecode, FirstFrameAfterSceneAndGyroUnits) {
  const auto p = decode(fx::messages("first_frame_after_scene.txt").at(0));
  ASSERT_TRUE(p.see && p.see->mypos && p.see->myorien);
  EXPECT_NEAR((*p.see->mypos - Eigen::Vector3d(0.0, -1.0, 1.64)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(*p.see->myorien, std::numbers::pi / 2, 1e-12);
  for (int j = 0; j < nao::kBaseJointCount; ++j) EXPECT_EQ(p.joint_angle[static_cast<std::size_t>(j)], 0.0);
  // GYR deg/s on the wire, rad/s inside.
  const std::string g = "(GYR (n torso) (rt 180.00 -90.00 0.50))";
  const auto q = decode(g);
  ASSERT_TRUE(q.gyro);
  EXPECT_NEAR(q.gyro->x(), std::numbers::pi, 1e-12);
  EXPECT_NEAR(q.gyro->y(), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(q.gyro->z(), 0.5 * kDeg, 1e-12);
}

TEST(PerceptionDecode, CompetitionConfigFramesParseWithoutGroundTruth) {
  const auto frames = fx::messages("comp_config_frames.txt");
  ASSERT_FALSE(frames.empty());
  bool any_see = false;
  for (const auto& f : frames) {
    const auto p = decode(f);
    if (p.see) {
      any_see = true;
      EXPECT_FALSE(p.see->mypos);
      EXPECT_FALSE(p.see->myorien);
    }
  }
  EXPECT_TRUE(any_see);
}

TEST(PerceptionDecode, UnknownPredicatesAndFieldsAreSkipped) {
  const auto p = decode(
      "(time (now 1.00))(GPS (n torso) (x 1))(GS (k left) (sl 1) (sr 2) (t 3.00) (pm PlayOn))"
      "(HJ (n hj9) (ax 3.00))(HJ (n hj1) (rt 5) (ax 90.00))");
  EXPECT_EQ(*p.game.score_left, 1);
  EXPECT_EQ(*p.game.score_right, 2);
  EXPECT_EQ(p.joint_count(), 1);
  EXPECT_NEAR(p.angle(Joint::HeadYaw), std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(format_perception(p),
            "(time (now 1.00))(GS (sl 1) (sr 2) (t 3.00) (pm PlayOn))(HJ (n hj1) (ax 90.00))");
}

TEST(PerceptionDecode, MalformedInputIsAnErrorWithOffset) {
  SexpDocument doc;
  Perception p;
  Status s = decode_perception("(time (now abc))", p, doc);
  EXPECT_EQ(s.code, Errc::bad_number);
  EXPECT_EQ(s.offset, 11u);
  s = decode_perception("(HJ (n hj1))", p, doc);
  EXPECT_EQ(s.code, Errc::missing_field);
  s = decode_perception("(ACC (n torso) (a 1 2))", p, doc);
  EXPECT_EQ(s.code, Errc::missing_field);
  s = decode_perception("(time (now 1e999))", p, doc);
  EXPECT_EQ(s.code, Errc::bad_number);
  s = decode_perception("(time (now 1)", p, doc);
  EXPECT_EQ(s.code, Errc::unterminated_list);
  s = decode_perception("(HJ (n hj1) (ax nan))", p, doc);
  EXPECT_EQ(s.code, Errc::bad_number);
  s = decode_perception("(FRP (n lf) (c 0 0 0) (f 0 0 inf))", p, doc);
  EXPECT_EQ(s.code, Errc::bad_number);
}

// The frame the real rcssserver3d 0.7.3 sends while a NAO walks, with `(pol nan nan nan)` as one
// line endpoint: only that line is dropped. The decoder before this rule rejected the frame.
TEST(PerceptionDecode, VisionNanLineDropsOnlyTheLine) {
  const std::string frame = fx::messages("vision_nan_line.txt").at(0);
  SexpDocument doc;
  Perception p;
  const Status s = decode_perception(frame, p, doc);
  ASSERT_FALSE(s) << s.to_string();
  EXPECT_EQ(p.dropped, 1);
  EXPECT_EQ(p.first_dropped.code, Errc::bad_number);
  EXPECT_EQ(frame.substr(p.first_dropped.offset, 3), "nan");
  EXPECT_EQ(p.joint_count(), 22);
  ASSERT_TRUE(p.see);
  ASSERT_TRUE(p.see->mypos);
  EXPECT_DOUBLE_EQ(p.see->mypos->x(), -1.43);
  ASSERT_TRUE(p.see->myorien);
  EXPECT_NEAR(*p.see->myorien, 0.92 * kDeg, 1e-12);
  // Everything else kept: the frame re-formatted equals the recording without that one line.
  const std::size_t nan = frame.find("(pol nan nan nan)");
  ASSERT_NE(nan, std::string::npos);
  const std::size_t line = frame.rfind("(L ", nan);
  const std::size_t line_end = frame.find(')', nan + 1) + 1;  // the nan pol's ')' then the L's
  ASSERT_EQ(frame[line_end], ')');
  std::string expected = frame.substr(0, line - 1) + frame.substr(line_end + 1);  // with its space
  EXPECT_EQ(format_perception(p), expected);
  std::size_t lines_in_frame = 0;
  for (std::size_t at = frame.find("(L "); at != std::string::npos; at = frame.find("(L ", at + 1))
    ++lines_in_frame;
  EXPECT_EQ(p.see->lines.size(), lines_in_frame - 1);
}

// The same rule for every element a controller can do without: vision objects, ground truth,
// hear entries and GS fields with unusable values are dropped alone, counted; an empty See is an
// empty vision.
TEST(PerceptionDecode, UnusableOptionalElementsAreDroppedAlone) {
  SexpDocument doc;
  Perception p;
  ASSERT_FALSE(decode_perception(
      "(time (now 2.00))(GS (team middle) (t 1.00) (pm PlayOn))(hear 1.0)(hear a b c d e)"
      "(See (B (pol inf 1 2)) (F1L (pol 1 2 3)) (mypos nan 0 0) (myorien 3.00) (ballpos 1 2)"
      " (P (team a) (id x) (head (pol 1 2 3))) (P (team b) (id 2) (head (pol 1 -nan 3)))"
      " (P (team a) (id 1) (head (pol 1 2 3)) (head (pol 1 2 3)) (head (pol 1 2 3))"
      " (head (pol 1 2 3)) (head (pol 1 2 3)) (head (pol 1 2 3))) (L (pol 1 2 3)))"
      "(HJ (n hj1) (ax 10.00))",
      p, doc));
  EXPECT_EQ(p.dropped, 10);
  EXPECT_EQ(p.first_dropped.code, Errc::bad_value);  // the GS team, first in the frame
  EXPECT_FALSE(p.game.team);
  EXPECT_EQ(p.game.play_mode, "PlayOn");
  EXPECT_TRUE(p.heard.empty());
  ASSERT_TRUE(p.see);
  EXPECT_EQ(p.see->objects.size(), 1u);  // F1L
  EXPECT_TRUE(p.see->find(Landmark::F1L));
  EXPECT_FALSE(p.see->mypos);
  EXPECT_FALSE(p.see->ballpos);
  ASSERT_TRUE(p.see->myorien);
  EXPECT_TRUE(p.see->lines.empty());
  EXPECT_EQ(p.joint_count(), 1);

  ASSERT_FALSE(decode_perception("(time (now 2.00))(See)", p, doc));
  EXPECT_EQ(p.dropped, 0);  // reset per frame
  ASSERT_TRUE(p.see);
  EXPECT_TRUE(p.see->objects.empty());
  EXPECT_FALSE(p.see->mypos);
}

TEST(PerceptionFormat, NumbersAreTwoDecimalsWithNegativeZero) {
  Perception p;
  p.time = 12.346;
  p.acc = Eigen::Vector3d(-1e-9, 0.0, -0.0);
  p.set_angle(Joint::HeadYaw, -0.001 * kDeg);
  p.set_angle(Joint::RToePitch, 10.0 * kDeg);
  p.see.emplace();
  EXPECT_EQ(format_perception(p),
            "(time (now 12.35))(ACC (n torso) (a -0.00 0.00 -0.00))(HJ (n hj1) (ax -0.00))(See )"
            "(HJ (n rlj7) (ax 10.00))");
}

}  // namespace
}  // namespace gaitswarm::simspark
