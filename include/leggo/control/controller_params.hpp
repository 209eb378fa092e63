#pragma once
// Parameters of the whole controller (config/controller.yaml).

#include <Eigen/Core>

#include "leggo/control/stance_force_solver.hpp"
#include "leggo/locomotion/locomotion_params.hpp"

namespace leggo::control {

struct ImpedanceParams {
  Eigen::Vector3d kp{5000.0, 5000.0, 5000.0};  ///< N/m per body axis
  Eigen::Vector3d kv{300.0, 300.0, 300.0};     ///< N·s/m per body axis
};

struct TipControllerParams {
  ImpedanceParams impedance;
  bool inverse_dynamics = true;  ///< add τ_ID of the leg's links
  bool stance_forces = true;     ///< add −Jᵀ f of the stance force solver
  double load_transition = 0.0;  ///< share of stance over which a foot's load ramps in and out
  double payload = 0.0;          ///< kg carried by the body, added to the solver's mass
  StanceForceParams solver;
};

struct ControllerParams {
  double control_rate = 800.0;  ///< Hz
  locomotion::LocomotionParams locomotion;
  TipControllerParams tip;
};

}  // namespace leggo::control
