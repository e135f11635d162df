#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "walk_config/config_reader.hpp"
#include "walk_tools/launch_file.hpp"

using namespace walk;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  std::string path = "/tmp/walk_tools_test_" + name;
  std::ofstream(path) << text;
  return path;
}

constexpr const char* kGood = R"(duration_s: 3
processes:
  - name: sim
    executable: walk_sim
    config: config/sim.yaml
    set: {timing: lockstep, pd: {kp: 3000}}
    restart: on_failure
    restart_limit: 4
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
  EXPECT_EQ(sim.restart_limit, 4u);
  EXPECT_EQ(spec.processes[1].restart_limit, 10u) << "the default";
  EXPECT_FALSE(spec.processes[1].autostart);
  const auto argv = tools::command_line(sim);
  const std::vector<std::string> expected{"walk_sim",    "--name",          "sim",   "--config",   "config/sim.yaml",
                                          "--set",       "timing=lockstep", "--set", "pd.kp=3000", "--set",
                                          "noise.seed=7"};
  EXPECT_EQ(argv, expected);
}

TEST(LaunchFile, BadFilesNameTheKey) {
  const auto expect_error = [](const std::string& text, const std::string& fragment,
                               const std::vector<config::Override>& overrides = {}) {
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
  expect_error("processes:\n  - {name: a, executable: x, restart_limit: -1}\n", "processes[0].restart_limit: expected");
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

TEST(LaunchFile, SkipLeavesTheProcessOutOrNamesTheUnknownProcess) {
  auto spec = tools::load_launch_file(write_file("good.yaml", kGood));
  const std::size_t before = spec.processes.size();
  tools::skip_process(spec, "bump");
  ASSERT_EQ(spec.processes.size(), before - 1);
  for (const auto& process : spec.processes) EXPECT_NE(process.name, "bump");
  try {
    tools::skip_process(spec, "bump");  // gone already
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--skip bump: no process named 'bump'"), std::string::npos) << e.what();
  }
}

namespace {

// A fresh directory per test, for launch files that include each other by relative path.
std::string fresh_dir() {
  char pattern[] = "/tmp/walk_launch_include_test_XXXXXX";
  return mkdtemp(pattern);
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string load_error(const std::string& path, const tools::LaunchArgs& args = {}) {
  try {
    tools::load_launch_file(path, {}, args);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* kBase = R"(args: {rate: 100, role: source}
processes:
  - name: source
    executable: walk_echo_node
    set: {role: $(var role), rate_hz: $(var rate)}
)";

}  // namespace

TEST(LaunchFile, ArgsAreSubstitutedAndIncludedProcessesComeFirst) {
  const std::string dir = fresh_dir();
  write(dir + "/base.yaml", kBase);
  write(dir + "/main.yaml", R"yaml(args: {out: runs/a.mcap, rate: 50, part: base}
include: [$(var part).yaml]
processes:
  - name: recorder
    executable: walk_record
    config: $(var part)/$(var part).yaml
    set: {output: "$(var out)"}
    args: [--x=$(var rate)]
)yaml");
  const auto spec = tools::load_launch_file(dir + "/main.yaml", {{"source.gain", "2"}}, {{"out", "/tmp/o.mcap"}});
  ASSERT_EQ(spec.processes.size(), 2u);
  const std::vector<std::string> source{"walk_echo_node", "--name",     "source", "--set", "role=source",
                                        "--set",          "rate_hz=50", "--set",  "gain=2"};
  EXPECT_EQ(tools::command_line(spec.processes[0]), source);  // the includer's rate, the base's role
  const std::vector<std::string> recorder{"walk_record",    "--name", "recorder",           "--config",
                                          "base/base.yaml", "--set",  "output=/tmp/o.mcap", "--x=50"};
  EXPECT_EQ(tools::command_line(spec.processes[1]), recorder);
}

TEST(LaunchFile, AnIncludedFileRunsAloneWithItsOwnDefaults) {
  const std::string dir = fresh_dir();
  write(dir + "/base.yaml", kBase);
  const auto spec = tools::load_launch_file(dir + "/base.yaml", {}, {{"rate", "7"}});
  EXPECT_EQ(tools::command_line(spec.processes[0])[6], "rate_hz=7");
}

TEST(LaunchFile, ArgAndIncludeErrorsNameTheFileAndKey) {
  const std::string dir = fresh_dir();
  write(dir + "/base.yaml", kBase);
  const auto error_of = [&](const std::string& text, const tools::LaunchArgs& args = {}) {
    write(dir + "/main.yaml", text);
    return load_error(dir + "/main.yaml", args);
  };
  const auto expect_in = [](const std::string& error, const std::string& fragment) {
    EXPECT_NE(error.find(fragment), std::string::npos) << error;
  };
  const std::string one = "processes:\n  - {name: a, executable: $(var exe)}\n";
  expect_in(error_of(one), "main.yaml: processes[0].executable: $(var exe): expected an arg declared under args:");
  expect_in(error_of("args: {exe: x}\n" + one, {{"colour", "red"}}),
            "main.yaml: --arg colour: expected an arg the launch declares (exe)");
  expect_in(error_of("args: {exe: }\n" + one), "main.yaml: args.exe: no default, so expected --arg exe=VALUE");
  EXPECT_EQ(error_of("args: {exe: }\n" + one, {{"exe", "x"}}), "no error");
  expect_in(error_of("processes:\n  - {name: a, executable: $(env HOME)}\n"),
            "main.yaml: processes[0].executable: expected $(var NAME), got \"$(env HOME)\"");
  expect_in(error_of("include: [base.yaml]\nprocesses:\n  - {name: source, executable: x}\n"),
            "main.yaml: processes[0].name: expected a name not used by another process, got \"source\" (also in " +
                dir + "/base.yaml)");
  expect_in(error_of("include: [nowhere.yaml]\n"), "main.yaml: include[0]: " + dir + "/nowhere.yaml: cannot open");
  expect_in(error_of("include: [base.yaml]\n", {{"rate", "fast"}}), "no error");  // the node checks rate_hz
  write(dir + "/loop.yaml", "include: [main.yaml]\n");
  expect_in(error_of("include: [loop.yaml]\n"), "loop.yaml: include[0]: include cycle: " + dir + "/main.yaml -> " +
                                                    dir + "/loop.yaml -> " + dir + "/main.yaml");
}

// Found by fuzzing: a YAML alias inside itself overflowed the stack, aliases of aliases or one file
// included many times over made the loader work for ever. Each is now an error naming the file.
TEST(LaunchFile, AliasLoopsAndIncludeExplosionsAreErrors) {
  const std::string dir = fresh_dir();
  const auto error_of = [&](const std::string& text) {
    write(dir + "/main.yaml", text);
    return load_error(dir + "/main.yaml");
  };
  const auto expect_in = [](const std::string& error, const std::string& fragment) {
    EXPECT_NE(error.find(fragment), std::string::npos) << error;
  };
  expect_in(error_of("processes:\n  - {name: a, executable: x, set: &s {a: *s}}\n"),
            "main.yaml: processes[0].set.a.a.a");
  expect_in(error_of("processes:\n  - {name: a, executable: x, set: &s {a: *s}}\n"),
            "levels (a YAML alias inside itself?)");
  std::string aliases = "x0: &x0 [v, v, v, v, v, v, v, v, v, v]\n";
  for (int i = 1; i < 8; ++i) {
    aliases += "x" + std::to_string(i) + ": &x" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) aliases += (j ? ", *x" : "*x") + std::to_string(i - 1);
    aliases += "]\n";
  }
  expect_in(error_of(aliases), "main.yaml: more than 100000 values");
  const auto includes = [](const std::string& file, int times) {
    std::string list = "include: [" + file;
    for (int j = 1; j < times; ++j) list += ", " + file;
    return list + "]\nprocesses: []\n";
  };
  write(dir + "/leaf.yaml", "processes: []\n");
  write(dir + "/part.yaml", includes("leaf.yaml", 40));
  expect_in(error_of(includes("part.yaml", 7)), "more than 256 launch files read through include:");
  expect_in(error_of("include: [.]\n"), "main.yaml: include[0]: " + dir);
  expect_in(error_of("include: [.]\n"), ": is a directory, expected a YAML file");
  // A name the file system refuses (ENAMETOOLONG) threw std::filesystem_error past the loader.
  expect_in(
      error_of("include: [" + std::string(300, 'a') + "]\n"),
      "main.yaml: include[0]: " + dir + "/" + std::string(300, 'a') + ": cannot resolve the path: File name too long");
}

TEST(LaunchFile, LaunchArgsOnTheCommandLineAreNameEqualsValue) {
  EXPECT_EQ(tools::parse_launch_arg("course=a=b.yaml"), (std::pair<std::string, std::string>{"course", "a=b.yaml"}));
  EXPECT_THROW(tools::parse_launch_arg("course"), config::ConfigError);
  EXPECT_THROW(tools::parse_launch_arg("1x=2"), config::ConfigError);
  EXPECT_THROW(tools::parse_launch_arg("a.b=2"), config::ConfigError);
}

TEST(LaunchFile, SecureModeGivesEachProcessItsIdentity) {
  const auto spec = tools::load_launch_file(write_file("identity.yaml", R"(processes:
  - name: sim
    executable: walk_sim
  - name: sim_b
    executable: walk_sim
    identity: sim
)"));
  EXPECT_EQ(spec.processes[0].identity, "sim") << "by default the process's name";
  EXPECT_EQ(spec.processes[1].identity, "sim");
  std::string path = "PATH=/bin", dir = "WALK_SECURITY_DIR=/certs", inherited_identity = "WALK_IDENTITY=launcher";
  char* secure[] = {path.data(), dir.data(), inherited_identity.data(), nullptr};
  EXPECT_EQ(tools::child_environment(spec.processes[1], secure),
            (std::vector<std::string>{"PATH=/bin", "WALK_SECURITY_DIR=/certs", "WALK_IDENTITY=sim"}));
  std::string empty_dir = "WALK_SECURITY_DIR=";
  char* plain[] = {path.data(), empty_dir.data(), nullptr};
  EXPECT_EQ(tools::child_environment(spec.processes[0], plain),
            (std::vector<std::string>{"PATH=/bin", "WALK_SECURITY_DIR="}))
      << "secure mode off: no identity";
}

TEST(LaunchFile, ContainerMembersJoinItsCommandLineAndAnIdleOneIsDropped) {
  constexpr const char* kContainers = R"(args: {box: layers}
processes:
  - name: force_layer
    executable: walk_force_layer
    config: config/control/force_layer.yaml
    container: $(var box)
  - name: bump_layer
    executable: walk_bump_layer
    set: {kp: 3}
    args: [--inactive]
    container: $(var box)
  - name: layers
    executable: walk_layer_container
  - name: spare
    executable: walk_layer_container
  - name: commander
    executable: walk_commander
)";
  auto spec = tools::load_launch_file(write_file("containers.yaml", kContainers));
  tools::gather_containers(spec);
  ASSERT_EQ(spec.processes.size(), 2u);  // the idle container and the two members are gone
  const auto& layers = spec.processes[0];
  EXPECT_EQ(layers.name, "layers");
  EXPECT_EQ(layers.members, (std::vector<std::string>{"force_layer", "bump_layer"}));
  EXPECT_EQ(tools::command_line(layers),
            (std::vector<std::string>{"walk_layer_container", "--name", "layers", "--", "walk_force_layer", "--name",
                                      "force_layer", "--config", "config/control/force_layer.yaml", "--",
                                      "walk_bump_layer", "--name", "bump_layer", "--set", "kp=3", "--inactive"}));
  EXPECT_EQ(tools::container_of(spec, "bump_layer"), "layers");
  EXPECT_EQ(tools::container_of(spec, "commander"), "");

  auto own = tools::load_launch_file(write_file("containers_own.yaml", kContainers), {}, {{"box", ""}});
  tools::gather_containers(own);
  EXPECT_EQ(own.processes.size(), 3u);  // force_layer, bump_layer and commander as processes of their own

  auto wrong = tools::load_launch_file(write_file("containers_wrong.yaml", kContainers), {}, {{"box", "nowhere"}});
  try {
    tools::gather_containers(wrong);
    FAIL() << "a container that is not a process was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("processes.force_layer.container: expected the name of a process"),
              std::string::npos)
        << e.what();
  }
}
