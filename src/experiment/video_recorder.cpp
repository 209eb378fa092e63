#include "leggo/experiment/video_recorder.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>

#include "leggo/experiment/follow_camera.hpp"

namespace leggo::experiment {

struct VideoRecorder::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

EGLDisplay surfacelessDisplay() {
  // Mesa's surfaceless platform renders with llvmpipe without any display.
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display != nullptr) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

VideoRecorder::VideoRecorder(const mjModel* model, const std::string& path, int width, int height, double fps)
    : egl_(new Egl), width_(width), height_(height), period_(1.0 / fps) {
  egl_->display = surfacelessDisplay();
  EGLint major = 0, minor = 0;
  if (egl_->display == EGL_NO_DISPLAY || eglInitialize(egl_->display, &major, &minor) != EGL_TRUE) {
    throw VideoError("cannot initialise EGL (Mesa's surfaceless platform): no video");
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                      EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (eglChooseConfig(egl_->display, config_attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    throw VideoError("EGL offers no RGBA8/depth24 OpenGL configuration: no video");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw VideoError("EGL cannot bind desktop OpenGL: no video");
  egl_->context = eglCreateContext(egl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (egl_->context == EGL_NO_CONTEXT ||
      eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE) {
    throw VideoError("cannot make a surfaceless OpenGL context current: no video");
  }

  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 4000);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  have_context_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width_ || context_.offHeight < height_) {
    throw VideoError("MuJoCo has no offscreen buffer of the video's size: no video");
  }
  setFollowCamera(model, camera_);

  rgb_.resize(static_cast<std::size_t>(3 * width_ * height_));
  flipped_.resize(rgb_.size());
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width_) + "x" +
                          std::to_string(height_) + " -r " + std::to_string(static_cast<int>(fps)) +
                          " -i - -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart '" +
                          path + "'";
  ffmpeg_ = popen(cmd.c_str(), "w");
  if (ffmpeg_ == nullptr) throw VideoError("cannot start ffmpeg: no video");
}

VideoRecorder::~VideoRecorder() {
  finish();
  if (have_context_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  if (egl_ != nullptr) {
    if (egl_->display != EGL_NO_DISPLAY) {
      eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
      eglTerminate(egl_->display);
    }
    delete egl_;
  }
}

void VideoRecorder::capture(const mjModel* model, mjData* data, const std::string& names, const std::string& values) {
  if (!due(data->time)) return;
  next_ += period_;
  const mjrRect viewport = {0, 0, width_, height_};
  mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  if (!names.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, names.c_str(), values.c_str(), &context_);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &context_);
  // OpenGL's rows run bottom to top.
  const std::size_t row = static_cast<std::size_t>(3 * width_);
  for (int y = 0; y < height_; ++y) {
    std::memcpy(flipped_.data() + static_cast<std::size_t>(y) * row,
                rgb_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }
  if (std::fwrite(flipped_.data(), 1, flipped_.size(), ffmpeg_) != flipped_.size()) {
    pclose(ffmpeg_);
    ffmpeg_ = nullptr;
    return;
  }
  ++frames_;
}

bool VideoRecorder::finish() {
  if (ffmpeg_ == nullptr) return frames_ > 0;
  const int status = pclose(ffmpeg_);
  ffmpeg_ = nullptr;
  return status == 0 && frames_ > 0;
}

}  // namespace leggo::experiment
