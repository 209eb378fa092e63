// The centroidal MPC against a rigid body simulated here, independently of
// the MPC's linear model: full rotation (R and the body rate, with the
// gyroscopic term), the moment arms from where the body really is, and
// half-millisecond steps. Checked: the MPC predicts what that body does under
// its plan; it holds a standing body; it walks and runs (with flight
// phases) a tripod at the commanded speed; every force stays in its
// pyramid; a solve allocates nothing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "leggo/diagnostics/alloc_counter.hpp"
#include "mpc_fixtures.hpp"

namespace leggo::control {
namespace {

using test::bruceMpcModel;
using test::kMpcFriction;

// A rigid body under gravity and foot forces, integrated in small steps.
struct RigidBody {
  Eigen::Vector3d p, v;       // world
  Eigen::Matrix3d R;          // world ← body
  Eigen::Vector3d w_body;     // body rate, body frame
  double mass;
  Eigen::Matrix3d inertia;

  MpcState state() const {
    MpcState s;
    s.rpy = {std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
    s.position = p;
    s.velocity = v;
    s.angular_velocity = R * w_body;
    return s;
  }

  void step(double h, const std::array<Eigen::Vector3d, 6>& foot, const std::array<Eigen::Vector3d, 6>& force) {
    Eigen::Vector3d f = Eigen::Vector3d(0, 0, -model::kGravity) * mass, moment = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < 6; ++i) {
      f += force[i];
      moment += (foot[i] - p).cross(force[i]);
    }
    v += h * f / mass;
    p += h * v;
    const Eigen::Vector3d body_moment = R.transpose() * moment;
    w_body += h * inertia.inverse() * (body_moment - w_body.cross(inertia * w_body));
    const double angle = (h * w_body).norm();
    if (angle > 0) R = R * Eigen::AngleAxisd(angle, w_body / (w_body.norm())).toRotationMatrix();
  }
};

RigidBody bruceBody(const CentroidalMpcModel& m) {
  return {Eigen::Vector3d(0, 0, test::bruce().stance_height), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
          Eigen::Vector3d::Zero(), m.mass, m.inertia};
}

// Standing on all six nominal footholds, with the reference: level, still,
// at the stance height over the start.
CentroidalMpcInput standing(const CentroidalMpcModel& m, const MpcState& now) {
  CentroidalMpcInput in;
  in.now = now;
  for (int k = 0; k < m.steps; ++k) {
    const auto s = static_cast<std::size_t>(k);
    in.reference[s].position = Eigen::Vector3d(0, 0, test::bruce().stance_height);
    for (std::size_t i = 0; i < 6; ++i) {
      in.contact[s][i] = true;
      const Eigen::Vector3d nominal = test::bruce().legs[i].nominal_foothold;
      in.foot[s][i] = Eigen::Vector3d(nominal.x(), nominal.y(), 0.0);
    }
  }
  return in;
}

TEST(CentroidalMpc, PredictsWhatARigidBodyDoesUnderItsPlan) {
  const CentroidalMpcModel m = bruceMpcModel(10, 0.02);
  CentroidalMpcData d(m);
  RigidBody body = bruceBody(m);
  body.R = (Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.04, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
               .toRotationMatrix();
  body.w_body = {0.4, -0.3, 0.2};  // still otherwise: the model's moment arms are about the reference CoM
  CentroidalMpcInput in = standing(m, body.state());
  for (auto& r : in.reference) r.rpy.z() = 0.3;
  const CentroidalMpcResult& r = solveCentroidalMpc(m, in, d);
  ASSERT_EQ(r.status, QpStatus::Solved);
  ASSERT_EQ(r.unknowns, 6 * 3 * m.steps);
  const auto plan = d.qp->solution();
  double worst_angle = 0, worst_position = 0, worst_rate = 0, worst_velocity = 0;
  const Eigen::Vector3d start_rate = body.state().angular_velocity;
  for (int k = 0; k < m.steps; ++k) {
    std::array<Eigen::Vector3d, 6> force;
    for (std::size_t i = 0; i < 6; ++i) force[i] = plan.segment<3>(18 * k + 3 * static_cast<int>(i));
    for (int sub = 0; sub < 40; ++sub) body.step(m.dt / 40, in.foot[0], force);
    const MpcState s = body.state();
    const auto predicted = d.predicted.segment<12>(12 * k);
    worst_angle = std::max(worst_angle, (s.rpy - predicted.segment<3>(0)).cwiseAbs().maxCoeff());
    worst_position = std::max(worst_position, (s.position - predicted.segment<3>(3)).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, (s.angular_velocity - predicted.segment<3>(6)).cwiseAbs().maxCoeff());
    worst_velocity = std::max(worst_velocity, (s.velocity - predicted.segment<3>(9)).cwiseAbs().maxCoeff());
  }
  // The translation is exact (world forces, held over each step); the
  // rotation's errors come from the small-angle model (attitude rates from
  // the yaw alone, the inertia turned by the yaw alone, no gyroscopic term)
  // over 0.2 s, each well below what the plan changes: the rates by about
  // their size. (Rates turned the wrong way by the yaw: 0.007 rad.)
  EXPECT_LT(worst_angle, 0.005);
  EXPECT_LT(worst_position, 1e-4);
  EXPECT_LT(worst_rate, 0.06 * start_rate.norm());
  EXPECT_LT(worst_velocity, 1e-6);
  const MpcState end = body.state();
  EXPECT_LT(end.angular_velocity.norm(), 0.5 * start_rate.norm());  // the plan does correct the body
}

// The CoM 5 cm ahead of the feet's centre: an equal share would pitch the
// body nose down, so the front feet must take more.
TEST(CentroidalMpc, HoldsAStandingBodyWithTheWeightSharedAndNoMoment) {
  const CentroidalMpcModel m = bruceMpcModel(10, 0.02);
  CentroidalMpcData d(m);
  RigidBody body = bruceBody(m);
  body.p.x() = 0.05;
  CentroidalMpcInput in = standing(m, body.state());
  for (MpcState& r : in.reference) r.position.x() = 0.05;
  const CentroidalMpcResult& r = solveCentroidalMpc(m, in, d);
  ASSERT_EQ(r.status, QpStatus::Solved);
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 6; ++i) {
    total += r.force[i];
    moment += (in.foot[0][i] - body.p).cross(r.force[i]);
  }
  const double weight = m.mass * model::kGravity;
  EXPECT_NEAR(total.z(), weight, 0.01 * weight);
  EXPECT_LT(total.head<2>().norm(), 0.01 * weight);
  EXPECT_LT(moment.norm(), 1.0);  // N·m
  for (std::size_t i = 0; i < 3; ++i)  // left and right mirror each other
    EXPECT_NEAR(r.force[i].z(), r.force[i + 3].z(), 0.01 * weight);
  EXPECT_GT(r.force[0].z(), r.force[2].z() + 0.05 * weight / 6);  // front over rear
  for (int k = 0; k < m.steps; ++k) {  // and the plan holds the weight to the horizon's end
    double planned = 0.0;
    for (int i = 0; i < 6; ++i) planned += d.qp->solution()(18 * k + 3 * i + 2);
    EXPECT_NEAR(planned, weight, 0.01 * weight) << "step " << k;
  }
}

struct Gait {
  double frequency, duty;
  // Tripod A (FL, RL, MR) from phase 0, tripod B (ML, FR, RR) from 0.5.
  bool stance(std::size_t leg, double t) const {
    const double offset = (leg == 0 || leg == 2 || leg == 4) ? 0.0 : 0.5;
    const double phase = std::fmod(t * frequency + 1.0 - offset, 1.0);
    return phase < duty;
  }
  // When the stance that holds (or next holds) `leg` at `t` began.
  double touchdown(std::size_t leg, double t) const {
    const double offset = (leg == 0 || leg == 2 || leg == 4) ? 0.0 : 0.5;
    return (std::floor(t * frequency - offset) + offset) / frequency;
  }
};

struct WalkResult {
  double speed = 0, height_error = 0, tilt = 0, sideways = 0;
  bool pyramids_held = true;
  int flight_steps = 0;
};

// The MPC in closed loop on the rigid body: footholds placed at touchdown
// under the hip where the body will be, half a stance ahead of the commanded
// motion (Raibert's rule); the last second's mean speed, worst height error
// and tilt.
WalkResult walk(const Gait& gait, double speed, int steps, double dt, double seconds) {
  const CentroidalMpcModel m = bruceMpcModel(steps, dt);
  CentroidalMpcData d(m);
  RigidBody body = bruceBody(m);
  const double height = test::bruce().stance_height, stance_time = gait.duty / gait.frequency;
  const auto foothold = [&](std::size_t leg, const Eigen::Vector3d& body_at_touchdown) {
    const Eigen::Vector3d nominal = test::bruce().legs[leg].nominal_foothold;
    return Eigen::Vector3d(body_at_touchdown.x() + nominal.x() + 0.5 * speed * stance_time,
                           body_at_touchdown.y() + nominal.y(), 0.0);
  };
  std::array<Eigen::Vector3d, 6> planted;
  std::array<double, 6> planted_at;
  planted_at.fill(-1.0);
  WalkResult out;
  double distance_start = 0;
  const int ticks = static_cast<int>(std::lround(seconds / dt));
  for (int tick = 0; tick < ticks; ++tick) {
    const double t = tick * dt;
    CentroidalMpcInput in;
    in.now = body.state();
    for (int k = 0; k < steps; ++k) {
      const auto s = static_cast<std::size_t>(k);
      const double tk = t + (k + 0.5) * dt;
      in.reference[s].position = Eigen::Vector3d(in.now.position.x() + speed * (k + 1) * dt, 0.0, height);
      in.reference[s].velocity = Eigen::Vector3d(speed, 0.0, 0.0);
      for (std::size_t i = 0; i < 6; ++i) {
        in.contact[s][i] = gait.stance(i, tk);
        const double down = gait.touchdown(i, tk);
        in.foot[s][i] = down == planted_at[i] ? planted[i]
                                              : foothold(i, in.now.position + Eigen::Vector3d(speed * (down - t), 0, 0));
      }
    }
    for (std::size_t i = 0; i < 6; ++i)
      if (in.contact[0][i] && gait.touchdown(i, t + 0.5 * dt) != planted_at[i]) {
        planted_at[i] = gait.touchdown(i, t + 0.5 * dt);
        planted[i] = in.foot[0][i];
      }
    const CentroidalMpcResult& r = solveCentroidalMpc(m, in, d);
    if (r.status != QpStatus::Solved) ADD_FAILURE() << "t = " << t << ": " << toString(r.status);
    for (const Eigen::Vector3d& f : r.force)
      if (std::hypot(f.x(), f.y()) > std::sqrt(2.0) * kMpcFriction * f.z() + 1e-6 || f.z() > test::kMpcNormalForceMax + 1e-6)
        out.pyramids_held = false;
    double pushed = 0.0;
    for (const Eigen::Vector3d& f : r.force) pushed += f.z();
    bool any = false;
    for (std::size_t i = 0; i < 6; ++i) any = any || in.contact[0][i];
    if (any && !(pushed > 0.0)) ADD_FAILURE() << "no force in stance at " << t;
    if (!any) ++out.flight_steps;
    for (int sub = 0; sub < 20; ++sub) body.step(dt / 20, in.foot[0], r.force);
    if (t >= seconds - 1.0) {
      if (distance_start == 0) distance_start = body.p.x();
      out.height_error = std::max(out.height_error, std::abs(body.p.z() - height));
      const MpcState s = body.state();
      out.tilt = std::max(out.tilt, std::max(std::abs(s.rpy.x()), std::abs(s.rpy.y())));
      out.sideways = std::max(out.sideways, std::abs(s.position.y()));
    }
  }
  out.speed = body.p.x() - distance_start;  // over the last second
  return out;
}

// The last second's speed within `speed_tolerance` of `speed`, its worst
// height error, tilt and sideways offset below theirs, every force in its pyramid.
struct WalkBounds {
  double speed, speed_tolerance, height_error, tilt, sideways;
};

void expectWalked(const WalkResult& w, const WalkBounds& b) {
  EXPECT_NEAR(w.speed, b.speed, b.speed_tolerance);
  EXPECT_LT(w.height_error, b.height_error);
  EXPECT_LT(w.tilt, b.tilt);
  EXPECT_LT(w.sideways, b.sideways);
  EXPECT_TRUE(w.pyramids_held);
}

TEST(CentroidalMpc, WalksATripodAtTheCommandedSpeed) {
  expectWalked(walk({1.77, 0.5}, 0.5, 16, 0.03, 4.0), {0.5, 0.05, 0.02, 0.05, 0.05});
}

TEST(CentroidalMpc, RunsATripodThroughItsFlightPhases) {
  const WalkResult w = walk({2.5, 0.4}, 1.8, 16, 0.02, 4.0);
  EXPECT_GT(w.flight_steps, 20);  // two flights of 40 ms per cycle
  expectWalked(w, {1.8, 0.1, 0.03, 0.08, 0.2});
}

TEST(CentroidalMpc, ASolveAllocatesNothingAndABadModelIsNamed) {
  const CentroidalMpcModel m = bruceMpcModel(16, 0.02);
  CentroidalMpcData d(m);
  CentroidalMpcInput in = standing(m, bruceBody(m).state());
  in.now.velocity = {0.3, -0.2, 0.0};
  (void)solveCentroidalMpc(m, in, d);
  const diagnostics::AllocationCounter counter;
  const QpStatus status = solveCentroidalMpc(m, in, d).status;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(status, QpStatus::Solved);
  CentroidalMpcModel longer = bruceMpcModel(10, 0.02);  // a workspace for 10 steps asked for 16
  CentroidalMpcData short_horizon(longer);
  EXPECT_EQ(solveCentroidalMpc(m, in, short_horizon).status, QpStatus::TooLarge);
  CentroidalMpcModel bad = m;
  bad.steps = 17;
  EXPECT_THROW(CentroidalMpcData{bad}, std::invalid_argument);
  bad = m;
  bad.force_weight = 0.0;
  ASSERT_NE(bad.problem(), nullptr);
  EXPECT_NE(std::string(bad.problem()).find("force_weight"), std::string::npos);
}

}  // namespace
}  // namespace leggo::control
