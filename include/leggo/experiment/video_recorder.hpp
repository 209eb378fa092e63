#pragma once
// Headless video of a run: MuJoCo renders offscreen into an EGL context
// (Mesa, surfaceless platform: no display, no GPU needed) with a camera that
// follows the robot, and ffmpeg encodes the frames to MP4 (H.264).

#include <mujoco/mujoco.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace leggo::experiment {

class VideoError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class VideoRecorder {
 public:
  /// Throws VideoError when EGL, the GL context or ffmpeg cannot be had.
  VideoRecorder(const mjModel* model, const std::string& path, int width = 800, int height = 450,
                double fps = 30.0);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Whether simulated time `t` has reached the next frame.
  bool due(double t) const { return ffmpeg_ != nullptr && t + 1e-9 >= next_; }
  /// Render a frame if simulated time has reached the next one, with the
  /// overlay's lines (names on the left column, values on the right) in
  /// the top-left corner; empty: none.
  void capture(const mjModel* model, mjData* data, const std::string& names = {}, const std::string& values = {});
  /// Close the encoder; false if it failed.
  bool finish();
  int frames() const { return frames_; }

 private:
  struct Egl;
  Egl* egl_ = nullptr;
  int width_, height_;
  double period_;
  double next_ = 0.0;
  int frames_ = 0;
  std::FILE* ffmpeg_ = nullptr;
  std::vector<unsigned char> rgb_, flipped_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  bool have_context_ = false;
};

}  // namespace leggo::experiment
