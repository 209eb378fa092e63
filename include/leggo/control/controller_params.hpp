#pragma once
// Parameters of the whole controller (config/controller.yaml). No field
// restates the file's values: they come from the loader (config/
// controller_loader.hpp) or from a test that states its own.

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "leggo/control/body_feedback.hpp"
#include "leggo/control/contact_detector.hpp"
#include "leggo/control/leg_health.hpp"
#include "leggo/control/stance_force_solver.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/control/map_localizer.hpp"
#include "leggo/control/path_follower.hpp"
#include "leggo/control/perceived_ground.hpp"
#include "leggo/control/track_hold.hpp"
#include "leggo/locomotion/locomotion_params.hpp"

namespace leggo::control {

struct ImpedanceParams {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();  ///< N/m per body axis
  Eigen::Vector3d kv = Eigen::Vector3d::Zero();  ///< N·s/m per body axis
};

struct TipControllerParams {
  ImpedanceParams impedance;
  bool inverse_dynamics = false;  ///< add τ_ID of the leg's links
  bool stance_forces = false;     ///< add −Jᵀ f of the stance force solver
  double load_transition = 0.0;   ///< share of stance over which a foot's load ramps in and out
  double payload = 0.0;           ///< kg carried by the body, added to the solver's mass
  StanceForceParams solver;
};

/// The paper's open-loop controller exactly, or it with the closed loop's
/// body feedback on the state estimate.
enum class ControllerMode : unsigned char { Paper, ClosedLoop };
/// "paper" or "closed_loop", as the controller file spells it.
inline const char* toString(ControllerMode m) { return m == ControllerMode::Paper ? "paper" : "closed_loop"; }
/// The mode a name spells, if it spells one.
inline std::optional<ControllerMode> controllerModeNamed(std::string_view name) {
  if (name == toString(ControllerMode::Paper)) return ControllerMode::Paper;
  if (name == toString(ControllerMode::ClosedLoop)) return ControllerMode::ClosedLoop;
  return std::nullopt;
}

/// "linear_kf" or "invariant_ekf", as the controller file's state_estimator.filter spells it.
inline const char* toString(EstimatorFilter f) {
  return f == EstimatorFilter::LinearKf ? "linear_kf" : "invariant_ekf";
}
/// The filter a name spells, if it spells one.
inline std::optional<EstimatorFilter> estimatorFilterNamed(std::string_view name) {
  if (name == toString(EstimatorFilter::LinearKf)) return EstimatorFilter::LinearKf;
  if (name == toString(EstimatorFilter::InvariantEkf)) return EstimatorFilter::InvariantEkf;
  return std::nullopt;
}

struct ControllerParams {
  ControllerMode mode = ControllerMode::Paper;
  double control_rate = 0.0;  ///< Hz
  locomotion::LocomotionParams locomotion;
  TipControllerParams tip;
  ContactDetectorParams contact;
  StateEstimatorParams estimator;
  BodyFeedbackParams body_feedback;  ///< used in ControllerMode::ClosedLoop
  TrackHoldParams track_hold;        ///< likewise
  PathFollowerParams path_follower;  ///< a path instead of a twist (both modes)
  LegHealthParams health;            ///< leg failure detection (both modes)
  PerceptionParams perception;       ///< used in ControllerMode::ClosedLoop
  MapLocalizerParams localization;   ///< pose corrections from outside (both modes)
};

}  // namespace leggo::control
