#pragma once
// Kinematic capability of a robot description: how long each leg's tip
// workspace is at stance height, and the fastest tripod walk the workspace and
// the joint speed limits allow. Pure computation on the model, no I/O.
//
// Method (also in the README, "leggo model"):
//  1. Reach. Along the fore–aft line through each leg's nominal foothold at
//     stance height, find how far forward and back the foot can go with the
//     analytic IK exact and inside the joint limits (1 mm march, then
//     bisection to 1 µm). The workspace is centred on the foothold so that
//     stance is symmetric: half-length = min(forward, backward reach).
//  2. Neighbours. Neighbouring legs on one side keep `neighbour_buffer`
//     between their workspaces in the ground plane: where their lateral
//     separation is less than the buffer, each may use at most half of the
//     fore–aft gap between their footholds minus the needed clearance.
//  3. Speed. A tripod step uses the shortest leg workspace as stride L. In stance
//     the foot moves back at the body speed v; in swing it returns L in the
//     swing time with a minimum-jerk profile (peak speed 1.875·L/T_swing at
//     mid-swing). With duty factor β, L = v·β/f, so the swing speed is
//     v·β/(1−β)·30τ²(1−τ)² and every joint rate scales linearly with v. The
//     top speed is the largest v for which |q̇| = |J⁻¹ ẋ| stays within every
//     joint's speed limit at every point of stance and swing on every leg.
//     Swing lift is left out: its vertical speed is zero at mid-swing, where
//     the horizontal speed and the joint rates peak.

#include <array>

#include "leggo/model/robot_model.hpp"

namespace leggo::model {

struct CapabilityOptions {
  double duty_factor = 0.5;        ///< tripod
  int samples_per_phase = 200;     ///< points checked along stance and along swing
};

struct LegWorkspace {
  double reach_forward = 0.0;   ///< m, from the foothold along +x, IK exact within limits
  double reach_backward = 0.0;  ///< m, from the foothold along −x
  double neighbour_limit = 0.0; ///< m, largest half-length the neighbours leave (inf if none)
  double reach_outward = 0.0;   ///< m, from the foothold sideways away from the body
  double reach_inward = 0.0;    ///< m, from the foothold sideways towards the body
  /// Sideways workspace, centred on the foothold like the fore–aft one.
  double lateralLength() const { return 2.0 * (reach_outward < reach_inward ? reach_outward : reach_inward); }
  double x_min = 0.0;           ///< m, body frame, usable workspace
  double x_max = 0.0;           ///< m, body frame
  double length() const { return x_max - x_min; }
  bool limited_by_neighbour = false;
};

struct SpeedLimit {
  double top_speed = 0.0;       ///< m/s
  double stride = 0.0;          ///< m, the shortest workspace: every leg walks it
  double step_frequency = 0.0;  ///< Hz at that speed, with the whole workspace as stride
  int limiting_leg = 0;
  int limiting_joint = 0;
  bool limited_in_swing = false;  ///< else in stance
};

struct Capability {
  std::array<LegWorkspace, kNumLegs> workspace;
  SpeedLimit speed;
  bool valid = false;  ///< false when some nominal foothold is not reachable
};

Capability analyseCapability(const RobotModel& robot, const CapabilityOptions& options = {});

/// Step 3 alone, for workspaces already found (e.g. another duty factor).
SpeedLimit speedLimit(const RobotModel& robot, const std::array<LegWorkspace, kNumLegs>& workspace,
                      const CapabilityOptions& options);

}  // namespace leggo::model
