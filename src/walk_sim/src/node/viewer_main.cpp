// walk_viewer: a window onto a running simulation (or any sensor driver with ground truth). It builds
// the same MuJoCo model from the URDF and the sim config (so the terrain matches), sets the measured
// joint angles (walk/sensor/state) and the true base pose (walk/sim/ground_truth) and draws them at
// 60 Hz. It only reads topics: it never affects the run. Without a display it says so and exits 2; for
// headless pictures use the simulator's `snapshots:` (PNG, offscreen).
//   walk_viewer --config config/sim/sim.yaml [--set scenario=config/scenarios/two_wedges.yaml]
#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <stdexcept>

#include "sim_node_config.hpp"
#include "walk_runtime/node.hpp"
#include "walk_runtime/node_main.hpp"
#include "walk_sim/robot_names.hpp"
#include "walk_sim/simulation.hpp"

using namespace walk;

namespace {

struct Window {
  GLFWwindow* handle = nullptr;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
};

bool open_window(const mjModel* m, Window& w) {
  if (!glfwInit()) return false;
  w.handle = glfwCreateWindow(1280, 720, "walk_viewer", nullptr, nullptr);
  if (w.handle == nullptr) return false;
  glfwMakeContextCurrent(w.handle);
  glfwSwapInterval(1);
  mjv_defaultScene(&w.scene);
  mjv_defaultCamera(&w.camera);
  mjv_defaultOption(&w.option);
  mjr_defaultContext(&w.context);
  mjv_makeScene(m, &w.scene, 2000);
  mjr_makeContext(m, &w.context, mjFONTSCALE_100);
  w.camera.distance = 2.5;
  w.camera.azimuth = 135;
  w.camera.elevation = -15;
  return true;
}

void draw(const mjModel* m, mjData* d, Window& window) {
  mj_kinematics(m, d);
  for (int i = 0; i < 3; ++i) window.camera.lookat[i] = d->qpos[i];
  window.camera.lookat[2] = 0.4;
  mjrRect viewport{0, 0, 0, 0};
  glfwGetFramebufferSize(window.handle, &viewport.width, &viewport.height);
  mjv_updateScene(m, d, &window.option, nullptr, &window.camera, mjCAT_ALL, &window.scene);
  mjr_render(viewport, &window.scene, &window.context);
  glfwSwapBuffers(window.handle);
  glfwPollEvents();
}

void close_window(Window& window) {
  mjv_freeScene(&window.scene);
  mjr_freeContext(&window.context);
  glfwTerminate();
}

int run_viewer(runtime::NodeRuntime& node) {
  const auto config = walk_sim::node::load_sim_node_config(node.load_config());
  walk_sim::Simulation sim(config.urdf_path, config.sim);
  const mjModel* m = sim.model();
  Window window;
  if (!open_window(m, window)) {
    throw std::runtime_error("no display (set DISPLAY, or use the simulator's snapshots: for PNGs)");
  }
  mjData* d = mj_makeData(m);
  runtime::Inbox<msg::SensorState> sensors;
  runtime::Inbox<msg::GroundTruth> truths;
  runtime::Reader<msg::SensorState> sensor_reader(node.dds(), topics::kSensorState,
                                                  [&](const msg::SensorState& s) { sensors.push(s); });
  runtime::Reader<msg::GroundTruth> truth_reader(node.dds(), topics::kGroundTruth,
                                                 [&](const msg::GroundTruth& g) { truths.push(g); });
  node.configured();
  unsigned long frames = 0;
  const int code = node.spin(
      [&] {
        sensors.drain([&](const msg::SensorState& s) {
          for (std::size_t j = 0; j < walk_sim::kJointNames.size(); ++j) {
            d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, walk_sim::kJointNames[j])]] = s.joint_position()[j];
          }
          node.record_tick(s.stamp().tick());
        });
        truths.drain([&](const msg::GroundTruth& g) {
          const auto& p = g.base_pose();
          const double qpos[7] = {p.position().x(),    p.position().y(),    p.position().z(),   p.orientation().w(),
                                  p.orientation().x(), p.orientation().y(), p.orientation().z()};
          for (int i = 0; i < 7; ++i) d->qpos[i] = qpos[i];
        });
        draw(m, d, window);
        ++frames;
        if (glfwWindowShouldClose(window.handle)) node.loop().request_stop();
      },
      1.0 / 60.0);
  std::fprintf(stderr, "[%s] drew %lu frames\n", node.name().c_str(), frames);
  close_window(window);
  mj_deleteData(d);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return runtime::run_node(argc, argv, "viewer", msg::NodeRole::ROLE_OTHER, run_viewer);
}
