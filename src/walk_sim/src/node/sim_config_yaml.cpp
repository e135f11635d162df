// YAML -> SimNodeConfig / Scenario. Every mapping is finish()ed, so a misspelt key is an error that
// names the file and the key path; every value is range-checked by the ConfigReader.
#include <cmath>

#include "sim_node_config.hpp"

namespace walk_sim::node {
namespace {

using walk::config::ConfigError;
using walk::config::ConfigReader;

constexpr double kDegToRad = M_PI / 180.0;

std::array<double, kJointCount> joint_array(const ConfigReader& cfg, const std::string& key,
                                            const std::array<double, kJointCount>& fallback, double min, double max) {
  if (!cfg.has(key)) {
    cfg.number_or(key, 0.0, min, max);  // marks the key as read
    return fallback;
  }
  const std::vector<double> values = cfg.numbers(key, kJointCount, min, max);
  std::array<double, kJointCount> out{};
  for (std::size_t i = 0; i < kJointCount; ++i) out[i] = values[i];
  return out;
}

void read_gains(const ConfigReader& cfg, PdGains& gains) {
  gains.kp_nm_per_rad = joint_array(cfg, "kp_nm_per_rad", gains.kp_nm_per_rad, 10.0, 1e6);
  gains.kd_nms_per_rad = joint_array(cfg, "kd_nms_per_rad", gains.kd_nms_per_rad, 0.0, 1e4);
  cfg.finish();
}

void read_joint_dynamics(const ConfigReader& cfg, JointDynamics& joints) {
  walk::config::read_params(cfg, JointDynamics::describe(), joints);
  cfg.finish();
}

void read_compliance(const ConfigReader& cfg, Compliance& c) {
  c.stiffness_nm_per_rad = joint_array(cfg, "stiffness_nm_per_rad", c.stiffness_nm_per_rad, 0.0, 1e7);
  c.damping_nms_per_rad = joint_array(cfg, "damping_nms_per_rad", c.damping_nms_per_rad, 0.0, 1e4);
  walk::config::read_params(cfg, Compliance::describe(), c);
  cfg.finish();
}

void read_contact(const ConfigReader& cfg, ContactParams& contact) {
  walk::config::read_params(cfg, ContactParams::describe(), contact);
  if (cfg.has("solimp")) {
    const auto v = cfg.numbers("solimp", 3, 0.0, 1.0);
    contact.solimp = {v[0], v[1], v[2]};
  } else {
    cfg.number_or("solimp", 0.0, 0.0, 1.0);
  }
  cfg.finish();
}

void read_noise(const ConfigReader& cfg, SensorNoise& noise) {
  walk::config::read_params(cfg, SensorNoise::describe(), noise);
  cfg.finish();
}

PerFootCorner<bool> read_corners(const ConfigReader& cfg, const std::string& key) {
  PerFootCorner<bool> out{};
  for (const std::string& name : cfg.texts_or(key, {})) {
    const auto corner = corner_by_name(name);
    if (!corner) {
      throw ConfigError(cfg.file() + ": " + cfg.path_of(key) +
                        ": expected corners among r_A r_B r_C r_D l_A l_B l_C l_D, got " + name);
    }
    out[corner->first][corner->second] = true;
  }
  return out;
}

std::array<double, kFootCount> per_foot(const ConfigReader& cfg, const std::string& key,
                                        const std::array<double, kFootCount>& fallback, double min, double max) {
  if (!cfg.has(key)) return fallback;
  const std::vector<double> v = cfg.numbers(key, kFootCount, min, max);
  return {v[0], v[1]};
}

void read_faults(const ConfigReader& cfg, SensorFaultConfig& faults) {
  faults.seed = static_cast<std::uint64_t>(cfg.integer_or("seed", 1, 0, 2147483647));
  faults.bump_dead = read_corners(cfg, "bump_dead");
  faults.bump_stuck = read_corners(cfg, "bump_stuck");
  faults.bump_noisy = read_corners(cfg, "bump_noisy");
  faults.bump_dropping = read_corners(cfg, "bump_dropping");
  walk::config::read_params(cfg, SensorFaultConfig::describe(), faults);
  faults.ft_spike_rate = per_foot(cfg, "ft_spike_rate", faults.ft_spike_rate, 0.0, 1.0);
  faults.ft_bias_n = per_foot(cfg, "ft_bias_n", faults.ft_bias_n, -500.0, 500.0);
  if (cfg.has("imu_drift_rad_per_s")) {
    const auto v = cfg.numbers("imu_drift_rad_per_s", 3, -0.5, 0.5);
    faults.imu_drift_rad_per_s = {v[0], v[1], v[2]};
  }
  cfg.finish();
}

void read_stance(const ConfigReader& cfg, StancePose& stance) {
  walk::config::read_params(cfg, StancePose::describe(), stance);
  cfg.finish();
  const double sole_tilt = stance.hip_pitch_rad + stance.knee_rad + stance.ankle_pitch_rad;
  if (std::abs(sole_tilt) > 1e-6) {
    throw ConfigError(cfg.file() + ": " + cfg.path_of("hip_pitch_rad + knee_rad + ankle_pitch_rad") +
                      ": expected 0 (soles flat), got " + std::to_string(sole_tilt));
  }
}

std::vector<Snapshot> read_snapshots(const ConfigReader& root) {
  std::vector<Snapshot> out;
  if (!root.has("snapshots")) {
    root.texts_or("snapshots", {});  // marks the key as read
    return out;
  }
  for (const auto& item : root.sections("snapshots")) {
    Snapshot shot;
    shot.time_s = item.number("time_s", 0.0, 1e6);
    shot.file = item.text("file");
    item.finish();
    out.push_back(shot);
  }
  return out;
}

WedgeObstacle read_wedge(const ConfigReader& cfg) {
  const double x = cfg.number("x_m", -100.0, 100.0);
  const double y = cfg.number("y_m", -100.0, 100.0);
  const double yaw = cfg.number_or("yaw_deg", 0.0, -180.0, 180.0) * kDegToRad;
  const double width = cfg.number("width_m", 0.01, 10.0);
  const double height = cfg.number("height_m", 0.001, 0.1);
  const double slope = cfg.number("slope_deg", 1.0, 45.0) * kDegToRad;
  const WedgeRise rise = cfg.choice("rise", {"x", "y"}) == "x" ? WedgeRise::kAlongX : WedgeRise::kAlongY;
  const double friction = cfg.number_or("friction", 1.0, 0.01, 5.0);
  cfg.finish();
  return make_wedge(x, y, yaw, width, height, slope, rise, friction);
}

BoxObstacle read_box(const ConfigReader& cfg) {
  BoxObstacle box;
  box.centre_x_m = cfg.number("x_m", -100.0, 100.0);
  box.centre_y_m = cfg.number("y_m", -100.0, 100.0);
  box.size_x_m = cfg.number("size_x_m", 0.005, 10.0);
  box.size_y_m = cfg.number("size_y_m", 0.005, 10.0);
  box.height_m = cfg.number("height_m", 0.001, 0.5);
  box.yaw_rad = cfg.number_or("yaw_deg", 0.0, -180.0, 180.0) * kDegToRad;
  box.friction = cfg.number_or("friction", 1.0, 0.01, 5.0);
  cfg.finish();
  return box;
}

TerrainRandomisation read_randomisation(const ConfigReader& cfg) {
  TerrainRandomisation r;
  r.enabled = cfg.flag_or("enabled", false);
  r.seed = static_cast<std::uint32_t>(cfg.integer_or("seed", 0, 0, 2147483647));
  r.position_range_m = cfg.number_or("position_range_m", 0.0, 0.0, 0.5);
  r.height_range_m = cfg.number_or("height_range_m", 0.0, 0.0, 0.05);
  r.slope_range_rad = cfg.number_or("slope_range_deg", 0.0, 0.0, 20.0) * kDegToRad;
  cfg.finish();
  return r;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const ConfigReader cfg = ConfigReader::load(path);
  Scenario scenario;
  scenario.file = path;
  scenario.terrain.ground_friction = cfg.number_or("ground_friction", 1.0, 0.01, 5.0);
  if (cfg.has("boxes")) {
    for (const auto& item : cfg.sections("boxes")) scenario.terrain.boxes.push_back(read_box(item));
  }
  if (cfg.has("wedges")) {
    for (const auto& item : cfg.sections("wedges")) scenario.terrain.wedges.push_back(read_wedge(item));
  }
  if (cfg.has("randomisation")) scenario.terrain.randomisation = read_randomisation(cfg.section("randomisation"));
  if (cfg.has("robot")) {
    const ConfigReader robot = cfg.section("robot");
    scenario.placement.x_m = robot.number_or("x_m", 0.0, -100.0, 100.0);
    scenario.placement.y_m = robot.number_or("y_m", 0.0, -100.0, 100.0);
    scenario.placement.drop_height_m = robot.number_or("drop_height_m", 0.0, 0.0, 0.2);
    robot.finish();
  }
  cfg.text_or("description", "");
  cfg.finish();
  return scenario;
}

SimNodeConfig load_sim_node_config(const ConfigReader& root) {
  SimNodeConfig c;
  c.file = root.file();
  SimProcessKeys keys;
  walk::config::read_params(root, SimProcessKeys::describe(), keys);
  const int control_rate_hz = keys.control_rate_hz;
  if (kPhysicsRateHz % control_rate_hz != 0) {
    throw ConfigError(root.file() + ": " + root.path_of("control_rate_hz") + ": expected a divisor of " +
                      std::to_string(kPhysicsRateHz) + " (physics steps per tick), got " +
                      std::to_string(control_rate_hz));
  }
  c.driver = walk::runtime::read_driver_keys(root, control_rate_hz);
  c.driver.ticks.max_time_s = keys.max_sim_time_s;
  c.urdf_path = root.text_or("urdf", c.urdf_path);
  c.scenario_path = root.text_or("scenario", "");
  c.sim.noise_seed = static_cast<std::uint64_t>(keys.seed);
  c.sim.encoder_offset_rad = joint_array(root, "encoder_offset_rad", c.sim.encoder_offset_rad, -0.1, 0.1);
  Terrain ground_error;  // the top-level keys; the scenario below brings the rest of the terrain
  walk::config::read_params(root, Terrain::describe(), ground_error);
  GroundUnevenness unevenness;
  if (root.has("ground_unevenness")) {
    const ConfigReader u = root.section("ground_unevenness");
    walk::config::read_params(u, GroundUnevenness::describe(), unevenness);
    unevenness.seed = static_cast<std::uint32_t>(u.integer_or("seed", 1, 0, 2147483647));
    u.finish();
  }
  if (root.has("pd_gains")) read_gains(root.section("pd_gains"), c.sim.gains);
  if (root.has("joint_dynamics")) read_joint_dynamics(root.section("joint_dynamics"), c.sim.joints);
  if (root.has("compliance")) read_compliance(root.section("compliance"), c.sim.compliance);
  if (root.has("contact")) read_contact(root.section("contact"), c.sim.contact);
  if (root.has("noise")) read_noise(root.section("noise"), c.sim.noise);
  if (root.has("faults")) read_faults(root.section("faults"), c.sim.faults);
  if (root.has("initial_pose")) read_stance(root.section("initial_pose"), c.stance);
  c.snapshots = read_snapshots(root);
  root.finish();

  if (!c.scenario_path.empty()) {
    const Scenario scenario = load_scenario(c.scenario_path);
    c.sim.terrain = scenario.terrain;
    c.placement = scenario.placement;
  }
  c.sim.terrain.ground_height_error_m = ground_error.ground_height_error_m;
  c.sim.terrain.ground_error_start_x_m = ground_error.ground_error_start_x_m;
  c.sim.terrain.ground_error_ramp_m = ground_error.ground_error_ramp_m;
  c.sim.terrain.unevenness = unevenness;
  c.sim.timestep_s = 1.0 / kPhysicsRateHz;
  return c;
}

}  // namespace walk_sim::node
