#include "walk_sim/snapshot.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

namespace walk_sim {
namespace {

/// An OSMesa context made current on a private RGBA buffer; destroyed with the object.
class OsMesaContext {
 public:
  OsMesaContext(int width, int height) : buffer_(static_cast<std::size_t>(width) * height * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create a GL context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  ~OsMesaContext() { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

void save_png(const Simulation& sim, const std::string& path, int width, int height, const CameraParams& camera) {
  const mjModel* m = sim.model();
  if (width <= 0 || height <= 0 || width > m->vis.global.offwidth || height > m->vis.global.offheight) {
    throw std::runtime_error("snapshot size " + std::to_string(width) + "x" + std::to_string(height) +
                             " outside the model's offscreen buffer");
  }
  OsMesaContext gl(width, height);
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  mjvCamera cam;
  mjv_defaultScene(&scene);
  mjv_defaultOption(&option);
  mjr_defaultContext(&context);
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat_m[i];
  cam.distance = camera.distance_m;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  mjv_makeScene(m, &scene, 2000);
  mjr_makeContext(m, &context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context);
  // The scene update reads mjData without changing the physics state.
  mjv_updateScene(m, const_cast<mjData*>(sim.data()), &option, nullptr, &cam, mjCAT_ALL, &scene);
  const mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &scene, &context);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &context);
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
  // OpenGL rows run bottom-up; PNG rows top-down.
  std::vector<unsigned char> flipped(rgb.size());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(rgb.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                flipped.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
  }
  write_png_rgb(path, width, height, flipped.data());
}

}  // namespace walk_sim
