#pragma once
// How far a run has come along the path its command asked for. The
// commanded twist, integrated from the pose the body had when the command
// first asked it to move (body-frame velocities turned by the path's own
// heading), traces the commanded path; the body's progress is the arc
// length of the path's point nearest to it. Walking sideways when asked to
// walk forward is no progress, and jitter adds none (unlike the walked
// path's length). A scenario that gives a path is measured along that path
// instead (followGiven). A run is stalled when its best progress has not grown by
// kStallStep while the command asked it to move for `stall_after` seconds.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "leggo/trajectory/tip_state.hpp"

namespace leggo::experiment {

class PathProgress {
 public:
  /// Progress that counts as progress against a stall, m.
  static constexpr double kStallStep = 0.05;
  /// The commanded path is kept as a polyline with points this far apart, m.
  static constexpr double kSpacing = 0.02;

  explicit PathProgress(double stall_after) : stall_after_(stall_after) {}
  /// Measure progress along a given path instead (world xy, m; a scenario's
  /// `path`): the commanded path is that one, and what the command has asked
  /// of it so far is its speed integrated, up to the path's length.
  void followGiven(const std::vector<Eigen::Vector2d>& polyline);

  /// One tick: the commanded twist in force over the last `dt` seconds, and
  /// the body's position (world xy, m) and heading (rad) now.
  void add(double dt, const trajectory::Twist& command, const Eigen::Vector2d& xy, double yaw);

  bool started() const { return started_; }
  double commanded() const { return commanded_; }  ///< m, the commanded path's length so far
  /// Where the commanded path is now (world xy, m; the body's start before it started).
  const Eigen::Vector2d& reference() const { return ref_xy_; }
  double progress() const { return progress_; }    ///< m, along it to the body's nearest point
  double best() const { return best_; }            ///< m, the most progress so far
  /// Progress over the commanded path (0 before it has length).
  double ratio() const { return commanded_ > 0.0 ? progress_ / commanded_ : 0.0; }
  bool stalled() const { return stalled_; }
  /// s the command has asked to move since progress last grew by kStallStep.
  double movingSinceProgress() const { return moving_since_best_; }

 private:
  void extendPath(double dt, const trajectory::Twist& command);
  void advanceGiven(double dt, const trajectory::Twist& command);
  void findNearest(const Eigen::Vector2d& xy);

  double stall_after_;
  bool started_ = false, stalled_ = false, given_ = false;
  Eigen::Vector2d ref_xy_ = Eigen::Vector2d::Zero();
  double ref_yaw_ = 0.0, commanded_ = 0.0, progress_ = 0.0, best_ = 0.0, moving_since_best_ = 0.0;
  std::vector<Eigen::Vector2d> points_;  // the commanded path, kSpacing apart; the last one moves with it
  std::vector<double> arc_;              // arc length at each point
  std::size_t nearest_ = 0;              // segment the body was nearest last tick
};

}  // namespace leggo::experiment
