#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "jump_sim/renderer.h"

namespace jump::sim {
namespace {

// A headless OpenGL context: Mesa's surfaceless EGL platform (no display server, no window).
class EglContext {
 public:
  EglContext() {
    setenv("EGL_PLATFORM", "surfaceless", 0);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display)
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw std::runtime_error("EGL: no display (is Mesa's libegl-mesa0 installed?)");
    // Surfaceless Mesa offers pbuffer configs only (the default EGL_SURFACE_TYPE, window, matches none).
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                              EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attribs, &config, 1, &count) || count < 1) {
      eglTerminate(display_);
      throw std::runtime_error("EGL: no RGBA8/depth24 OpenGL config");
    }
    eglBindAPI(EGL_OPENGL_API);
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT || !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      eglTerminate(display_);
      throw std::runtime_error("EGL: cannot make a surfaceless OpenGL context current");
    }
  }
  ~EglContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

const RunSample& sampleAt(const RunLog& log, double t) {
  size_t best = 0;
  for (size_t i = 0; i < log.samples.size(); ++i)
    if (std::abs(log.samples[i].t - t) < std::abs(log.samples[best].t - t)) best = i;
  return log.samples[best];
}

}  // namespace

void renderSnapshotStrip(const RobotModel& robot, const SimConfig& config, const JumpTask& task, const RunLog& log,
                         double planned_touchdown, const StripOptions& o, const std::string& png_path) {
  if (log.samples.empty()) throw std::runtime_error("renderSnapshotStrip: the run log is empty");
  if (o.frames < 1 || o.width < 16 || o.height < 16 || o.width > 1280 || o.height > 960)
    throw std::runtime_error("renderSnapshotStrip: frames >= 1 and 16..1280 x 16..960 px per frame");
  MujocoPlant plant(robot, config, &task);
  EglContext egl;
  const mjModel* m = plant.mjModel();
  mjData* d = plant.mjData();
  mjvScene scene;
  mjvOption vopt;
  mjrContext con;
  mjvCamera cam;
  mjv_defaultScene(&scene);
  mjv_defaultOption(&vopt);
  mjr_defaultContext(&con);
  mjv_defaultCamera(&cam);
  mjv_makeScene(m, &scene, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  if (con.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con);
    mjv_freeScene(&scene);
    throw std::runtime_error("MuJoCo: offscreen framebuffer not available");
  }

  const double t0 = log.plan_start_time >= 0 ? log.plan_start_time : log.samples.front().t;
  const double t_end = o.end >= 0 ? o.end : planned_touchdown + 0.35;
  // Frame what the robot actually did: the span of B over the strip's time window (and the target).
  const Vec3 target = task.targetPosition(robot);
  const bool frontal = isFrontal(task.family);
  Vec3 lo = target, hi = target;
  for (const auto& s : log.samples) {
    if (s.t < t0 + o.start || s.t > t0 + t_end) continue;
    lo = lo.cwiseMin(s.pos_W);
    hi = hi.cwiseMax(s.pos_W);
  }
  lo = lo.cwiseMin(Vec3::Zero());
  const double along = frontal ? hi.y() - lo.y() : hi.x() - lo.x();
  const double aspect = static_cast<double>(o.width) / o.height;
  // MuJoCo's default vertical field of view is 45 deg: visible width ~ 2 D tan(22.5 deg) * aspect.
  const double fit_width = (along + 1.3) / (2 * std::tan(22.5 * M_PI / 180) * aspect);
  // Vertically from just below the ground to the legs above an inverted trunk (~0.45 m above B).
  const double fit_height = (hi.z() + 0.5) / (2 * std::tan(22.5 * M_PI / 180));
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = 0.5 * (lo.x() + hi.x());
  cam.lookat[1] = 0.5 * (lo.y() + hi.y());
  cam.lookat[2] = 0.5 * (hi.z() + 0.4);
  cam.distance = std::max(fit_width, fit_height);
  cam.azimuth = frontal ? 180.0 : 90.0;  // side view of sagittal jumps (x to the right), front view of frontal
  cam.elevation = task.family == JumpFamily::kYawSpin ? -35.0 : -5.0;

  const int W = o.width * o.frames, H = o.height;
  std::vector<unsigned char> strip(static_cast<size_t>(W) * H * 3), frame(static_cast<size_t>(o.width) * H * 3);
  for (int k = 0; k < o.frames; ++k) {
    const double ts = o.frames == 1 ? o.start : o.start + (t_end - o.start) * k / (o.frames - 1);
    const RunSample& s = sampleAt(log, t0 + ts);
    plant.setState(s.pos_W, s.quat, s.q, Vec3::Zero(), Vec3::Zero(), JointVector{});
    mjv_updateScene(m, d, &vopt, nullptr, &cam, mjCAT_ALL, &scene);
    const mjrRect viewport = {0, 0, o.width, o.height};
    mjr_render(viewport, &scene, &con);
    char label[64];
    std::snprintf(label, sizeof(label), "t = %.2f s", s.t - t0);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label, nullptr, &con);
    mjr_readPixels(frame.data(), nullptr, viewport, &con);
    for (int y = 0; y < H; ++y)  // OpenGL rows are bottom-up
      std::copy(frame.begin() + static_cast<long>(H - 1 - y) * o.width * 3,
                frame.begin() + static_cast<long>(H - y) * o.width * 3,
                strip.begin() + (static_cast<long>(y) * W + static_cast<long>(k) * o.width) * 3);
  }
  mjr_freeContext(&con);
  mjv_freeScene(&scene);
  writePng(png_path, W, H, strip);
}

}  // namespace jump::sim
