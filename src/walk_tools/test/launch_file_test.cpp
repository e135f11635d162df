#include <gtest/gtest.h>

#include <fstream>

#include "walk_config/config_reader.hpp"
#include "walk_tools/launch_file.hpp"

using namespace walk;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/walk_tools_test_" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kGood = R"(duration_s: 3
processes:
  - name: sim
    executable: walk_sim
    config: config/sim.yaml
    set: {timing: lockstep, pd: {kp: 3000}}
    restart: on_failure
  - name: bump
    executable: walk_bump
    autostart: false
)";

}  // namespace

TEST(LaunchFile, LoadsProcessesOverridesAndPolicies) {
  const auto spec =
      tools::load_launch_file(write_file("good.yaml", kGood), {{"sim.noise.seed", "7"}, {"duration_s", "9"}});
  EXPECT_DOUBLE_EQ(spec.duration_s, 9.0);
  ASSERT_EQ(spec.processes.size(), 2u);
  const auto& sim = spec.processes[0];
  EXPECT_EQ(sim.restart, tools::RestartPolicy::kOnFailure);
  EXPECT_FALSE(spec.processes[1].autostart);
  const auto argv = tools::command_line(sim);
  const std::vector<std::string> expected{"walk_sim",    "--name",          "sim",   "--config",   "config/sim.yaml",
                                          "--set",       "timing=lockstep", "--set", "pd.kp=3000", "--set",
                                          "noise.seed=7"};
  EXPECT_EQ(argv, expected);
}

TEST(LaunchFile, BadFilesNameTheKey) {
  const auto expect_error = [](const std::string& text, const std::string& fragment,
                               std::vector<config::Override> overrides = {}) {
    const std::string path = write_file("bad.yaml", text);
    try {
      tools::load_launch_file(path, overrides);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("processes:\n  - name: a\n", "processes[0].executable: missing");
  expect_error("processes:\n  - {name: a, executable: x, restart: sometimes}\n",
               "processes[0].restart: expected one of never on_failure always");
  expect_error("processes:\n  - {name: a, executable: x, colour: red}\n", "unknown key(s): processes[0].colour");
  expect_error("processes:\n  - {name: a, executable: x}\n  - {name: a, executable: y}\n",
               "processes[1].name: expected a name not used");
  expect_error("durration_s: 3\nprocesses: []\n", "unknown key(s): durration_s");
  expect_error("processes: []\n", "no process named 'sim'", {{"sim.kp", "1"}});
}

TEST(LaunchFile, StartInactiveAddsTheFlagOrNamesTheUnknownProcess) {
  auto spec = tools::load_launch_file(write_file("good.yaml", kGood));
  tools::start_inactive(spec, "bump");
  EXPECT_EQ(tools::command_line(spec.processes[1]).back(), "--inactive");
  EXPECT_THROW(tools::start_inactive(spec, "nobody"), config::ConfigError);
}
