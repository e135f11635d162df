// config/sim/sim.yaml and config/scenarios/*.yaml through the validated reader.
#include <gtest/gtest.h>

#include <cmath>

#include "node_test_support.hpp"

namespace walk_sim::node {
namespace {

using walk::config::ConfigError;
using walk::config::ConfigReader;

SimNodeConfig from_text(const std::string& yaml) {
  return load_sim_node_config(ConfigReader(YAML::Load(yaml), "inline.yaml"));
}

std::string error_of(const std::string& yaml) {
  try {
    from_text(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SimConfigYaml, RepositoryConfigLoads) {
  const SimNodeConfig c = test::repo_sim_config();
  EXPECT_EQ(c.control_rate_hz(), 200);
  EXPECT_EQ(c.steps_per_tick(), 5);
  EXPECT_EQ(c.driver.ticks.timing, Timing::kLockstep);
  EXPECT_EQ(c.driver.ticks.hold_after_missed_ticks, 20);
  EXPECT_DOUBLE_EQ(c.driver.ticks.republish_period_s, 2.0);
  EXPECT_DOUBLE_EQ(c.stance.knee_rad, 0.55);
  EXPECT_DOUBLE_EQ(c.stance.feet_y_separation_m, 0.195);
  EXPECT_DOUBLE_EQ(c.sim.gains.kp_nm_per_rad[3], 20000.0);
  EXPECT_TRUE(c.sim.joints.servo_tracks_velocity);
  // The repository's compliance is the struct's default (unit tests build SimConfig{}): keep them one.
  EXPECT_EQ(c.sim.compliance.stiffness_nm_per_rad, walk_sim::Compliance{}.stiffness_nm_per_rad);
  EXPECT_EQ(c.sim.compliance.damping_nms_per_rad, walk_sim::Compliance{}.damping_nms_per_rad);
  EXPECT_DOUBLE_EQ(c.sim.compliance.scale, 1.0);
  EXPECT_EQ(c.sim.gains.kp_nm_per_rad, walk_sim::PdGains{}.kp_nm_per_rad);
  EXPECT_DOUBLE_EQ(c.sim.timestep_s, 0.001);
  EXPECT_TRUE(c.sim.terrain.wedges.empty());
}

TEST(SimConfigYaml, RepositoryConfigInjectsNoFault) { EXPECT_FALSE(test::repo_sim_config().sim.faults.any()); }

TEST(SimConfigYaml, FaultsSection) {
  const SimNodeConfig c = from_text(
      "faults: {bump_dead: [r_B], bump_stuck: [l_D], bump_noise_m: 0.004, ft_spike_rate: [0.1, 0],"
      " ft_bias_n: [0, 50], imu_drift_rad_per_s: [0, 0.01, 0], seed: 3}");
  EXPECT_TRUE(c.sim.faults.bump_dead[0][1]);
  EXPECT_TRUE(c.sim.faults.bump_stuck[1][3]);
  EXPECT_FALSE(c.sim.faults.bump_dead[0][0]);
  EXPECT_DOUBLE_EQ(c.sim.faults.bump_noise_m, 0.004);
  EXPECT_DOUBLE_EQ(c.sim.faults.ft_spike_rate[0], 0.1);
  EXPECT_DOUBLE_EQ(c.sim.faults.ft_bias_n[1], 50.0);
  EXPECT_DOUBLE_EQ(c.sim.faults.imu_drift_rad_per_s[1], 0.01);
  EXPECT_EQ(c.sim.faults.seed, 3u);
  EXPECT_NE(error_of("faults: {bump_dead: [r_E]}").find("faults.bump_dead: expected corners among r_A"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {ft_bias_n: [0]}").find("faults.ft_bias_n"), std::string::npos);
  EXPECT_NE(error_of("faults: {bump_dropout_rate: 2}").find("faults.bump_dropout_rate: expected a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {dead: [r_A]}").find("unknown key(s): faults.dead"), std::string::npos);
}

TEST(SimConfigYaml, EmptyConfigGivesDefaults) {
  const SimNodeConfig c = from_text("{}");
  EXPECT_EQ(c.control_rate_hz(), 200);
  EXPECT_EQ(c.urdf_path, "config/robot/surena_v.urdf");
  EXPECT_TRUE(c.scenario_path.empty());
  EXPECT_EQ(c.sim.noise_seed, 1u);
  EXPECT_DOUBLE_EQ(c.sim.terrain.ground_height_error_m, 0.0);
  EXPECT_DOUBLE_EQ(c.sim.terrain.ground_error_start_x_m, 0.2);
  EXPECT_DOUBLE_EQ(c.sim.terrain.ground_error_ramp_m, 0.5);
  EXPECT_DOUBLE_EQ(c.stance.hip_pitch_rad, -0.275);
}

TEST(SimConfigYaml, ErrorsNameFileKeyAndExpectation) {
  EXPECT_NE(error_of("control_rate_hz: 300").find("inline.yaml: control_rate_hz: expected a divisor of 1000"),
            std::string::npos);
  EXPECT_NE(error_of("control_rate_hz: 2000").find("control_rate_hz: expected an integer in [1, 1000]"),
            std::string::npos);
  EXPECT_NE(error_of("timing: fast").find("timing: expected one of lockstep realtime"), std::string::npos);
  EXPECT_NE(error_of("noise: {force_nn: 1}").find("unknown key(s): noise.force_nn"), std::string::npos);
  EXPECT_NE(error_of("pd_gains: {kp_nm_per_rad: [1, 2]}").find("pd_gains.kp_nm_per_rad: expected a list of 12"),
            std::string::npos);
  EXPECT_NE(error_of("initial_pose: {knee_rad: 0.6}").find("expected 0 (soles flat)"), std::string::npos);
  EXPECT_NE(error_of("snapshots: [{time_s: 1}]").find("snapshots[0].file: missing"), std::string::npos);
  EXPECT_NE(error_of("scenario: /nonexistent.yaml").find("/nonexistent.yaml: cannot open"), std::string::npos);
  EXPECT_NE(error_of("typo_key: 1").find("unknown key(s): typo_key"), std::string::npos);
  EXPECT_NE(error_of("initial_pose: {feet_y_separation_m: 0.5}")
                .find("initial_pose.feet_y_separation_m: expected a number in [0.1, 0.4]"),
            std::string::npos);
  EXPECT_NE(error_of("ground_height_error_m: 0.1").find("ground_height_error_m: expected a number in [-0.05, 0.05]"),
            std::string::npos);
  EXPECT_NE(error_of("seed: 1.5").find("seed: expected an integer"), std::string::npos);
  EXPECT_NE(error_of("faults: {ft_spike_n: -1}").find("faults.ft_spike_n: expected a number in [0, 2000]"),
            std::string::npos);
}

TEST(SimConfigYaml, SnapshotsAndRealtimeKeys) {
  const SimNodeConfig c = from_text(
      "timing: realtime\nrealtime: {hold_after_missed_ticks: 7}\ncontrol_rate_hz: 1000\n"
      "snapshots: [{time_s: 2.5, file: /tmp/a.png}]\nmax_sim_time_s: 3");
  EXPECT_EQ(c.driver.ticks.timing, Timing::kRealtime);
  EXPECT_EQ(c.driver.ticks.hold_after_missed_ticks, 7);
  EXPECT_EQ(c.steps_per_tick(), 1);
  ASSERT_EQ(c.snapshots.size(), 1u);
  EXPECT_DOUBLE_EQ(c.snapshots[0].time_s, 2.5);
  EXPECT_EQ(c.snapshots[0].file, "/tmp/a.png");
  EXPECT_DOUBLE_EQ(c.driver.ticks.max_time_s, 3.0);
}

/// Ankle of footstep i (1..10) of the 0.25 m walk from x = 0, left first.
struct Footstep {
  double x, y;
};
Footstep footstep(int i) { return {0.25 * i, (i % 2 == 1) ? 0.0975 : -0.0975}; }

bool sole_centre_on(const WedgeObstacle& w, const Footstep& f) {
  const double sole_x = f.x + 0.035;  // sole centre ahead of the ankle (URDF)
  const double along = w.rise == WedgeRise::kAlongX ? sole_x - w.centre_x_m : f.y - w.centre_y_m;
  const double across = w.rise == WedgeRise::kAlongX ? f.y - w.centre_y_m : sole_x - w.centre_x_m;
  return std::abs(along) < w.length_m / 2 && std::abs(across) < w.width_m / 2;
}

TEST(Scenario, TwoWedgesAreThePapersObstaclesOnTheWalkingPath) {
  const Scenario s = load_scenario(test::repo_path("config/scenarios/two_wedges.yaml"));
  ASSERT_EQ(s.terrain.wedges.size(), 2u);
  int rolled = 0, pitched = 0;
  for (const WedgeObstacle& w : s.terrain.wedges) {
    EXPECT_LE(w.height_m, 0.025);
    const double slope_deg = w.slope_rad() * 180.0 / M_PI;
    EXPECT_GE(slope_deg, 7.0);
    EXPECT_LE(slope_deg, 12.0);
    (w.rise == WedgeRise::kAlongX ? pitched : rolled)++;
    int feet_on_it = 0;
    for (int i = 1; i <= 10; ++i) feet_on_it += sole_centre_on(w, footstep(i));
    EXPECT_EQ(feet_on_it, 1) << "exactly one footstep lands on the wedge at x = " << w.centre_x_m;
  }
  EXPECT_EQ(rolled, 1);
  EXPECT_EQ(pitched, 1);
  EXPECT_FALSE(s.terrain.randomisation.enabled);
  EXPECT_EQ(s.terrain.randomisation.seed, 7u);
}

TEST(Scenario, RandomisedWedgesStayInThePapersRange) {
  Scenario s = load_scenario(test::repo_path("config/scenarios/two_wedges.yaml"));
  for (std::uint32_t seed = 0; seed < 50; ++seed) {
    s.terrain.randomisation.enabled = true;
    s.terrain.randomisation.seed = seed;
    for (const WedgeObstacle& w : randomised(s.terrain).wedges) {
      EXPECT_LE(w.height_m, 0.025 + 1e-12);
      EXPECT_GE(w.slope_rad() * 180.0 / M_PI, 7.0 - 1e-9);
      EXPECT_LE(w.slope_rad() * 180.0 / M_PI, 12.0 + 1e-9);
    }
  }
}

TEST(Scenario, WedgeDropPlacesTheRobotAboveTheWedge) {
  const SimNodeConfig c = test::repo_sim_config("config/scenarios/wedge_drop.yaml");
  ASSERT_EQ(c.sim.terrain.wedges.size(), 1u);
  EXPECT_NEAR(c.sim.terrain.wedges[0].height_m, 0.025, 1e-12);
  EXPECT_NEAR(c.sim.terrain.wedges[0].slope_rad(), 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.placement.drop_height_m, 0.03);
}

TEST(Scenario, BadWedgeNamesTheItem) {
  const std::string path = "/tmp/walk_sim_bad_scenario.yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("wedges:\n  - {x_m: 1, y_m: 0, width_m: 0.2, height_m: 0.02, slope_deg: 10, rise: z}\n", f);
  std::fclose(f);
  try {
    load_scenario(path);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": wedges[0].rise: expected one of x y"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace walk_sim::node
