// Kinect rendering backends: MuJoCo's renderer on an offscreen EGL context, or mj_ray.
#include "ajar/sim/kinect_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <mujoco/mujoco.h>
#if AJAR_SIM_HAVE_EGL
#include <EGL/egl.h>
#endif

#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/mjcf_builder.hpp"

namespace ajar::sim {

struct KinectRenderer::Impl {
  const mjModel* m = nullptr;
  mjData* d = nullptr;
  int camera = -1;
  int ray_threads = 2;
  int W = KinectIntrinsics::kWidth, H = KinectIntrinsics::kHeight;  // rendered size
  KinectIntrinsics K;  // of the rendered size
#if AJAR_SIM_HAVE_EGL
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
#endif
  bool gl = false;
  mjvScene scene;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  std::vector<float> gl_depth;
  std::vector<uint8_t> gl_rgb;

  ~Impl() {
    if (gl) {
      mjr_freeContext(&con);
      mjv_freeScene(&scene);
    }
#if AJAR_SIM_HAVE_EGL
    if (display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
      eglTerminate(display);
    }
#endif
    if (d) mj_deleteData(d);
  }

  // Returns an empty string on success, else why EGL is not usable.
  std::string init_egl() {
#if AJAR_SIM_HAVE_EGL
    setenv("EGL_PLATFORM", "surfaceless", 0);  // no display server: keep a caller's choice
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) return "eglGetDisplay failed";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return "eglInitialize failed (error " + std::to_string(eglGetError()) + ")";
    const EGLint attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                              EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER,
                              EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &n) || n < 1) {
      const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 24, EGL_NONE};
      if (!eglChooseConfig(display, any, &config, 1, &n) || n < 1) return "no EGL config with OpenGL and a depth buffer";
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(OpenGL) failed";
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) return "eglCreateContext failed (error " + std::to_string(eglGetError()) + ")";
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) return "eglMakeCurrent (surfaceless) failed";
    mjv_defaultScene(&scene);
    mjv_makeScene(m, &scene, 2000);
    mjr_defaultContext(&con);
    mjr_makeContext(m, &con, mjFONTSCALE_100);
    gl = true;
    if (con.offWidth < KinectIntrinsics::kWidth || con.offHeight < KinectIntrinsics::kHeight) {
      return "offscreen buffer smaller than 640 x 480";
    }
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = camera;
    mjv_defaultOption(&opt);
    gl_depth.resize(static_cast<size_t>(W) * H);
    gl_rgb.resize(gl_depth.size() * 3);
    return "";
#else
    return "built without EGL (libEGL / libOpenGL not found at configure time)";
#endif
  }

  void render_gl(std::vector<float>& depth, std::vector<uint8_t>& rgb) {
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scene);
    // The cheapest passes: no shadows, reflections, skybox or anti-aliasing.
    scene.flags[mjRND_SHADOW] = 0;
    scene.flags[mjRND_REFLECTION] = 0;
    scene.flags[mjRND_SKYBOX] = 0;
    const mjrRect viewport{0, 0, W, H};
    mjr_render(viewport, &scene, &con);
    mjr_readPixels(gl_rgb.data(), gl_depth.data(), viewport, &con);
    const double extent = m->stat.extent;
    const double zn = m->vis.map.znear * extent, zf = m->vis.map.zfar * extent;
    depth.resize(gl_depth.size());
    rgb.resize(gl_rgb.size());
    for (int v = 0; v < H; ++v) {
      const int src = H - 1 - v;  // OpenGL rows start at the bottom
      for (int u = 0; u < W; ++u) {
        const float b = gl_depth[static_cast<size_t>(src) * W + u];
        // Window depth to eye z for a standard perspective projection.
        depth[static_cast<size_t>(v) * W + u] = b >= 1.0f ? 0.0f : static_cast<float>(zn * zf / (zf - b * (zf - zn)));
      }
      std::copy_n(gl_rgb.data() + static_cast<size_t>(src) * W * 3, W * 3, rgb.data() + static_cast<size_t>(v) * W * 3);
    }
  }

  void render_rays(std::vector<float>& depth, std::vector<uint8_t>& rgb) {
    depth.assign(static_cast<size_t>(W) * H, 0.0f);
    rgb.assign(depth.size() * 3, 0);
    const mjtNum* p = d->cam_xpos + 3 * camera;
    const mjtNum* R = d->cam_xmat + 9 * camera;  // MuJoCo camera: x right, y up, looks along -z
    auto rows = [&](int v0, int v1) {
      for (int v = v0; v < v1; ++v) {
        for (int u = 0; u < W; ++u) {
          const double x = (u - K.cx) / K.fx, y = (v - K.cy) / K.fy;  // optical, z = 1
          const double cam[3] = {x, -y, -1.0};
          mjtNum dir[3];
          mju_mulMatVec(dir, R, cam, 3, 3);
          int geom = -1;
          // With an unnormalised direction, mj_ray's distance is in units of its length: the
          // optical z is then the distance itself.
          const mjtNum t = mj_ray(m, d, p, dir, nullptr, 1, -1, &geom);
          if (t < 0 || geom < 0) continue;
          const size_t i = static_cast<size_t>(v) * W + u;
          depth[i] = static_cast<float>(t);
          for (int c = 0; c < 3; ++c) rgb[3 * i + c] = static_cast<uint8_t>(std::clamp(m->geom_rgba[4 * geom + c], 0.f, 1.f) * 255);
        }
      }
    };
    const int n = std::max(1, ray_threads);
    std::vector<std::thread> pool;
    for (int k = 1; k < n; ++k) pool.emplace_back(rows, H * k / n, H * (k + 1) / n);
    rows(0, H / n);
    for (auto& t : pool) t.join();
  }
};

KinectRenderer::KinectRenderer(const World& world, ajar::config::Renderer choice, int ray_threads, int downsample)
    : impl_(std::make_unique<Impl>()) {
  if (downsample != 1 && downsample != 2 && downsample != 4) {
    throw std::invalid_argument("Kinect renderer: downsample " + std::to_string(downsample) + " (use 1, 2 or 4)");
  }
  impl_->W = KinectIntrinsics::kWidth / downsample;
  impl_->H = KinectIntrinsics::kHeight / downsample;
  // Pixel centres of the coarse image: the same field of view, fx / downsample.
  impl_->K.fx /= downsample;
  impl_->K.fy /= downsample;
  impl_->K.cx = (impl_->W - 1) / 2.0;
  impl_->K.cy = (impl_->H - 1) / 2.0;
  impl_->m = world.model();
  impl_->d = mj_makeData(impl_->m);
  impl_->camera = mj_name2id(impl_->m, mjOBJ_CAMERA, names::kCamera);
  impl_->ray_threads = ray_threads;
  if (impl_->camera < 0) throw std::runtime_error("world model has no camera 'kinect'");
  if (choice == ajar::config::RENDER_RAY) {
    backend_ = Backend::kRay;
    note_ = "mj_ray per pixel (asked for)";
    return;
  }
  const std::string why = impl_->init_egl();
  if (why.empty()) {
    backend_ = Backend::kEgl;
    note_ = "MuJoCo renderer on offscreen EGL";
    return;
  }
  if (choice == ajar::config::RENDER_EGL) throw std::runtime_error("Kinect renderer: EGL asked for but unusable: " + why);
  backend_ = Backend::kRay;
  note_ = "EGL unusable (" + why + "), falling back to mj_ray per pixel";
}

KinectRenderer::~KinectRenderer() = default;

int KinectRenderer::width() const { return impl_->W; }
int KinectRenderer::height() const { return impl_->H; }

void KinectRenderer::render(const std::vector<double>& qpos, std::vector<float>& depth_m, std::vector<uint8_t>& rgb) {
  auto& I = *impl_;
  std::copy_n(qpos.data(), std::min<size_t>(qpos.size(), I.m->nq), I.d->qpos);
  mj_kinematics(I.m, I.d);
  mj_camlight(I.m, I.d);
  if (backend_ == Backend::kEgl) I.render_gl(depth_m, rgb);
  else I.render_rays(depth_m, rgb);
}

}  // namespace ajar::sim
