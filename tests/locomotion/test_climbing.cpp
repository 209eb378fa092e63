// The climbing half of the Locomotion Engine (swing_adaptation.hpp,
// stumble.hpp): the step found between the feet's grounds against a least
// squares fit made here another way (Householder QR on the design matrix,
// not the engine's normal equations); the apex and the reflex on synthetic
// grounds and a synthetic blocked foot, measured from the commanded tips;
// and no allocation while a reflex fires.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <functional>

#include "config_fixtures.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"
#include "leggo/locomotion/stumble.hpp"
#include "leggo/locomotion/swing_adaptation.hpp"

namespace leggo::locomotion {
namespace {

using gait::Signal;
constexpr double kDt = 1.0 / 800.0;
using Points = std::array<Eigen::Vector3d, model::kNumLegs>;

// Bruce's footholds' layout (x, y) with heights z.
Points layout(const std::array<double, model::kNumLegs>& z) {
  const std::array<double, 6> x = {0.45, 0.0, -0.45, 0.45, 0.0, -0.45}, y = {0.5, 0.55, 0.5, -0.5, -0.55, -0.5};
  Points p;
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {x[i], y[i], z[i]};
  return p;
}

// The residuals' range about the least-squares plane, by QR.
double rangeByQr(const Points& p) {
  Eigen::Matrix<double, 6, 3> a;
  Eigen::Matrix<double, 6, 1> b;
  for (int i = 0; i < 6; ++i) {
    a.row(i) << 1.0, p[static_cast<std::size_t>(i)].x(), p[static_cast<std::size_t>(i)].y();
    b(i) = p[static_cast<std::size_t>(i)].z();
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const Eigen::Matrix<double, 6, 1> r = b - a * c;
  return r.maxCoeff() - r.minCoeff();
}

TEST(SwingAdaptation, TheStepIsTheGroundsSpreadAboutTheirPlane) {
  // A ramp: every ground on one plane, no step.
  Points ramp = layout({0, 0, 0, 0, 0, 0});
  for (auto& q : ramp) q.z() = 0.05 + 0.36 * q.x() - 0.1 * q.y();
  EXPECT_NEAR(groundStep(ramp), 0.0, 1e-12);
  // Stairs (the front pair a riser up, the rear a riser down) and a rock
  // under one foot, on the ramp and off it.
  for (const auto& z : {std::array<double, 6>{0.1, 0, -0.1, 0.1, 0, -0.1}, std::array<double, 6>{0.08, 0, 0, 0, 0, 0},
                        std::array<double, 6>{0.02, -0.03, 0.01, 0.1, -0.06, 0.0}}) {
    Points p = layout(z);
    EXPECT_NEAR(groundStep(p), rangeByQr(p), 1e-12);
    for (auto& q : p) q.z() += 0.36 * q.x() - 0.1 * q.y();
    EXPECT_NEAR(groundStep(p), rangeByQr(p), 1e-12);
  }
  // Collinear feet span no plane.
  Points line = layout({0.1, 0, 0, 0, 0, 0});
  for (auto& q : line) q.y() = 0.0;
  EXPECT_EQ(groundStep(line), 0.0);
}

TEST(SwingAdaptation, AStepIsHeldThenForgottenWithItsTimeConstant) {
  EXPECT_EQ(rememberStep(0.02, 0.1, 4.0, kDt), 0.1);  // higher: at once
  double held = 0.1;
  for (int k = 0; k < 3200; ++k) held = rememberStep(held, 0.01, 4.0, kDt);  // 4 s
  EXPECT_NEAR(held - 0.01, 0.09 * std::exp(-1.0), 1e-12);
  EXPECT_EQ(rememberStep(0.05, std::nan(""), 4.0, kDt), 0.05);
}

TEST(SwingAdaptation, TheApexIsTheSwingHeightOnEvenGroundAndClearsAStepUpToTheMost) {
  TerrainParams t = test::controllerConfig().locomotion.terrain;
  t.step_clearance = 0.05;
  t.swing_height_max = 0.15;
  EXPECT_EQ(adaptedApex(0.1, t, 0.0, 0.0), 0.1);
  EXPECT_EQ(adaptedApex(0.1, t, 0.049, 0.0), 0.1);  // exactly: a flat walk's swings are unchanged
  EXPECT_NEAR(adaptedApex(0.1, t, 0.08, 0.0), 0.13, 1e-15);
  EXPECT_EQ(adaptedApex(0.1, t, 0.3, 0.0), 0.15);
  EXPECT_NEAR(adaptedApex(0.1, t, 0.0, 0.03), 0.13, 1e-15);
  EXPECT_EQ(adaptedApex(0.1, t, 0.08, 0.05), 0.15);
}

TEST(Stumble, TheLagIsMeasuredAlongTheSwingsHorizontalWay) {
  const Eigen::Vector3d liftoff(0.0, 0.0, -0.4), foothold(0.3, 0.4, -0.3);  // way (0.6, 0.8)
  const Eigen::Vector3d commanded(0.15, 0.2, -0.25);
  EXPECT_NEAR(lagAlongSwing(commanded, commanded - Eigen::Vector3d(0.03, 0.04, 0.1), liftoff, foothold), 0.05, 1e-15);
  EXPECT_NEAR(lagAlongSwing(commanded, commanded + Eigen::Vector3d(0.03, 0.04, 0.0), liftoff, foothold), -0.05, 1e-15);
  EXPECT_NEAR(lagAlongSwing(commanded, commanded + Eigen::Vector3d(0.04, -0.03, 0.0), liftoff, foothold), 0.0, 1e-15);
  EXPECT_EQ(lagAlongSwing(commanded, liftoff, liftoff, liftoff + Eigen::Vector3d(0, 0, 0.1)), 0.0);
  EXPECT_EQ(blockedTime(0.004, 0.05, 0.045, kDt), 0.004 + kDt);
  EXPECT_EQ(blockedTime(0.004, 0.04, 0.045, kDt), 0.0);
}

// The closed loop's engine as configured.
const LocomotionModel& adaptingModel() {
  static const LocomotionModel m = [] {
    LocomotionParams p = test::controllerConfig().locomotion;
    p.adapt_frequency = true;
    p.adapt_terrain = true;
    return LocomotionModel(test::bruce(), p, test::gaitTable());
  }();
  return m;
}

// A walk at 0.3 m/s on synthetic ground: each foot is down once its
// commanded tip reaches `ground` (nominal foothold height plus an offset
// per leg) and measured where commanded, unless `hold` keeps it.
struct Walk {
  double highest_apex = 0.0;   ///< m, the most a swing's commanded tip rose above the higher of its ends
  double lowest_apex = 1e9;
  int stumbles = 0;
  bool stepped_back = false;   ///< the commanded tip went to the held foot at the stumble
  double apex_after_stumble = 0.0;
};

using Hold = std::function<bool(int leg, double t, Signal signal)>;
Walk walk(const std::array<double, 6>& offset, double seconds, const Hold& hold = nullptr) {
  const LocomotionModel& m = adaptingModel();
  LocomotionData d(m, "tripod");
  locomotion::setTwist(d, {0.3, 0.0, 0.0});
  LocomotionOutput o;
  std::array<bool, 6> contact{};
  std::array<Eigen::Vector3d, 6> where{};
  std::array<double, 6> start_z{}, top{}, last_z{};
  std::array<bool, 6> stumbled_swing{}, in_swing{};
  for (int i = 0; i < 6; ++i) where[static_cast<std::size_t>(i)] = m.nominalFoothold(i);
  Walk w;
  for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
    const double t = k * kDt;
    for (int i = 0; i < 6; ++i) locomotion::setFoot(d, i, contact[static_cast<std::size_t>(i)], where[static_cast<std::size_t>(i)]);
    locomotion::tick(m, d, kDt, o);
    for (std::size_t i = 0; i < 6; ++i) {
      const auto& leg = o.legs[i];
      const double ground = m.nominalFoothold(static_cast<int>(i)).z() + offset[i];
      if (leg.stumbled) {
        ++w.stumbles;
        stumbled_swing[i] = true;
        w.stepped_back = w.stepped_back || (leg.tip.position - where[i]).head<2>().norm() < 0.005;
      }
      const bool swinging = leg.signal != Signal::Stance;
      if (swinging && !in_swing[i]) {
        start_z[i] = last_z[i];
        top[i] = leg.tip.position.z();
      }
      if (swinging) top[i] = std::max(top[i], leg.tip.position.z());
      if (!swinging && in_swing[i] && t > 2.0) {
        const double apex = top[i] - std::max(start_z[i], leg.tip.position.z());
        w.highest_apex = std::max(w.highest_apex, apex);
        w.lowest_apex = std::min(w.lowest_apex, apex);
        if (stumbled_swing[i]) w.apex_after_stumble = std::max(w.apex_after_stumble, apex);
      }
      if (!swinging) stumbled_swing[i] = false;
      in_swing[i] = swinging;
      last_z[i] = leg.tip.position.z();
      contact[i] = leg.tip.position.z() <= ground + 1e-9;
      const bool held = hold && hold(static_cast<int>(i), t, leg.signal);
      if (!held) where[i] = leg.tip.position;
    }
  }
  return w;
}

TEST(Climbing, SwingsRiseForTheStepBetweenTheFeetAndStayAtTheSwingHeightOnEvenGround) {
  const LocomotionModel& m = adaptingModel();
  const double h = m.params().swing_height;
  const TerrainParams& t = m.params().terrain;
  ASSERT_GT(t.swing_height_max, h + 0.02) << "the shipped file leaves the apex no room to rise";
  const Walk even = walk({0, 0, 0, 0, 0, 0}, 8.0);
  EXPECT_NEAR(even.highest_apex, h, 0.01);
  EXPECT_EQ(even.stumbles, 0);
  // Two feet on 8 cm rocks: the grounds spread 8 cm about their plane.
  const Walk rocks = walk({0.08, 0, 0, 0, 0.08, 0}, 8.0);
  const double asked = std::min(t.swing_height_max, 0.08 + t.step_clearance);
  EXPECT_GT(rocks.lowest_apex, asked - 0.01);
  EXPECT_LT(rocks.highest_apex, t.swing_height_max + 0.01);
}

TEST(Climbing, ABlockedSwingStepsBackToItsFootAndRisesHigher) {
  const LocomotionModel& m = adaptingModel();
  const TerrainParams& t = m.params().terrain;
  // FL's foot stops in its midswings after 3 s, as against a riser; the
  // others fly free.
  const Walk blocked = walk({0, 0, 0, 0, 0, 0}, 8.0,
                            [](int leg, double time, Signal s) { return leg == 0 && time > 3.0 && s == Signal::Midswing; });
  EXPECT_GE(blocked.stumbles, 2);
  EXPECT_TRUE(blocked.stepped_back);
  EXPECT_GT(blocked.apex_after_stumble, m.params().swing_height + 0.5 * t.stumble_raise);
  EXPECT_LT(blocked.highest_apex, t.swing_height_max + 0.01);
}

TEST(Climbing, AReflexAllocatesNothing) {
  const LocomotionModel& m = adaptingModel();
  LocomotionData d(m, "tripod");
  locomotion::setTwist(d, {0.3, 0.0, 0.0});
  LocomotionOutput o;
  locomotion::tick(m, d, kDt, o);
  int stumbles = 0;
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k < 6400; ++k) {
    for (int i = 0; i < 6; ++i) {
      const auto u = static_cast<std::size_t>(i);
      // Every swing held at its start; every stance foot on its ground.
      Eigen::Vector3d where = o.legs[u].tip.position;
      if (o.legs[u].signal == Signal::Midswing) where = d.legs[u].target.liftoff_point;
      locomotion::setFoot(d, i, o.legs[u].signal == Signal::Stance, where);
    }
    locomotion::tick(m, d, kDt, o);
    for (const auto& leg : o.legs) stumbles += leg.stumbled ? 1 : 0;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(stumbles, 0);
}

// Perception: a foothold the map shows higher is planned there before any
// foot has found it, and a rise on the way raises that swing's apex; what
// the map does not know leaves the blind plan as it was.
TEST(Climbing, FootholdsAndApexesFollowTheGroundTheMapShows) {
  const LocomotionModel& m = adaptingModel();
  const TerrainParams& t = m.params().terrain;
  for (const bool known : {true, false}) {
    SCOPED_TRACE(known);
    LocomotionData d(m, "tripod");
    locomotion::setTwist(d, {0.3, 0.0, 0.0});
    LocomotionOutput o;
    double dz = 0.0, apex0 = 0.0, apex2 = 0.0;  // FL against RL, of its tripod
    for (int k = 0; k < static_cast<int>(4.0 / kDt); ++k) {
      for (int i = 0; i < 6; ++i) {
        const auto u = static_cast<std::size_t>(i);
        locomotion::setFoot(d, i, o.legs[u].signal == Signal::Stance, o.legs[u].tip.position);
      }
      // FL's next foothold 5 cm up, an 8 cm rise on the way beyond that.
      locomotion::setPerceivedGround(d, 0, known, 0.05, 0.08);
      locomotion::tick(m, d, kDt, o);
      if (o.legs[0].signal == Signal::Midswing && o.legs[2].signal == Signal::Midswing) {
        dz = d.legs[0].target.touchdown.position.z() - d.legs[2].target.touchdown.position.z();
        apex0 = d.legs[0].target.swing_height;
        apex2 = d.legs[2].target.swing_height;
      }
    }
    EXPECT_NEAR(dz, known ? 0.05 : 0.0, 0.01);
    EXPECT_NEAR(apex0, known ? std::min(t.swing_height_max, 0.08 + t.step_clearance) : m.params().swing_height, 1e-9);
    EXPECT_EQ(apex2, m.params().swing_height);
  }
}

// Perception: a foothold the map moves off an edge lands where it was moved
// to, relative to the same leg's foothold on the same walk without the
// shift (the other tripod's legs stay as they were), and a swing already in
// its touchdown curve keeps the foothold it was planned to.
TEST(Climbing, AFootholdMovedOffAnEdgeIsPlannedThereUntilItsSwingDescends) {
  const LocomotionModel& m = adaptingModel();
  // FL's touchdown target at the end of each midswing and at each
  // touchdown; `from_descent` sets the shift only while a swing descends.
  auto walkWith = [&](const Eigen::Vector2d& shift, bool from_descent) {
    LocomotionData d(m, "tripod");
    locomotion::setTwist(d, {0.3, 0.0, 0.0});
    LocomotionOutput o;
    Eigen::Vector3d midswing = Eigen::Vector3d::Zero(), touchdown = Eigen::Vector3d::Zero(),
                    other = Eigen::Vector3d::Zero();
    for (int k = 0; k < static_cast<int>(4.0 / kDt); ++k) {
      for (int i = 0; i < 6; ++i) {
        const auto u = static_cast<std::size_t>(i);
        locomotion::setFoot(d, i, o.legs[u].signal == Signal::Stance, o.legs[u].tip.position);
      }
      const bool descending = o.legs[0].signal == Signal::Touchdown;
      locomotion::setPerceivedShift(d, 0, !from_descent || descending ? shift : Eigen::Vector2d::Zero());
      locomotion::tick(m, d, kDt, o);
      if (o.legs[0].signal == Signal::Midswing) midswing = d.legs[0].target.touchdown.position;
      if (o.legs[0].signal == Signal::Touchdown) touchdown = d.legs[0].target.touchdown.position;
      if (o.legs[1].signal == Signal::Midswing) other = d.legs[1].target.touchdown.position;
    }
    return std::array<Eigen::Vector3d, 3>{midswing, touchdown, other};
  };
  const Eigen::Vector2d back(-0.06, 0.03);
  const auto plain = walkWith(Eigen::Vector2d::Zero(), false);
  const auto moved = walkWith(back, false);
  const auto late = walkWith(back, true);
  EXPECT_LT((moved[0].head<2>() - plain[0].head<2>() - back).norm(), 1e-9);
  EXPECT_LT((moved[1].head<2>() - plain[1].head<2>() - back).norm(), 1e-9);
  EXPECT_LT((moved[2] - plain[2]).norm(), 1e-9);  // ML, of the other tripod
  EXPECT_LT((late[1] - plain[1]).norm(), 1e-9);   // set in the touchdown curve: too late for it
}

}  // namespace
}  // namespace leggo::locomotion
