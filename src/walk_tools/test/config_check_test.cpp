// walk_launch --check's runner, with real child processes (sh scripts standing in for the nodes).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "walk_tools/config_check.hpp"

using namespace walk::tools;

namespace {

// A script as the executable; it sees the node command line: --name NAME ... --check-config.
ProcessSpec script(const std::string& name, const std::string& body) {
  static const std::string dir = [] {
    char pattern[] = "/tmp/walk_config_check_test_XXXXXX";
    return std::string(mkdtemp(pattern));
  }();
  const std::string path = dir + "/" + name + ".sh";
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  chmod(path.c_str(), 0755);
  ProcessSpec spec;
  spec.name = name;
  spec.executable = path;
  spec.config = "config/x.yaml";
  spec.overrides = {{"kp", "3"}};
  return spec;
}

}  // namespace

TEST(ConfigCheck, RunsTheProcessWithItsCommandLineAndCheckConfig) {
  const auto check = check_config(script(
      "args", R"([ "$*" = "--name args --config config/x.yaml --set kp=3 --check-config" ] || { echo "got $*"; exit 1; }
echo "[args] configuration OK")"));
  EXPECT_TRUE(check.ok) << check.reason;
  EXPECT_EQ(check.output, "[args] configuration OK\n");
}

// A process that refuses its configuration: the check fails with the error line it printed and its exit code.
struct Refusal {
  const char* test;
  const char* process;
  const char* script;
  const char* reason;
};

class ConfigCheckRefusal : public testing::TestWithParam<Refusal> {};

TEST_P(ConfigCheckRefusal, GivesItsErrorLineAndExitCode) {
  const auto check = check_config(script(GetParam().process, GetParam().script));
  EXPECT_FALSE(check.ok);
  EXPECT_EQ(check.reason, GetParam().reason);
}

INSTANTIATE_TEST_SUITE_P(
    ConfigCheck, ConfigCheckRefusal,
    testing::Values(
        Refusal{"ARefusal", "refuses",
                "echo '[refuses] starting' >&2\necho '[refuses] config/x.yaml: kp: expected a number in [0, "
                "1], got \"3\"' >&2\nexit 2",
                "[refuses] config/x.yaml: kp: expected a number in [0, 1], got \"3\" (exit code 2)"},
        // A usage error names the error, not the help hint.
        Refusal{"AUsageError", "old",
                "echo 'old: error: --check-config: not an option' >&2\necho 'Run with --help for more "
                "information.' >&2\nexit 2",
                "old: error: --check-config: not an option (exit code 2)"}),
    [](const testing::TestParamInfo<Refusal>& info) { return std::string(info.param.test); });

TEST(ConfigCheck, AProcessThatDoesNotEndIsKilledAtTheTimeOut) {
  const auto start = std::chrono::steady_clock::now();
  const auto check = check_config(script("hangs", "exec sleep 30"), 0.3);
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.reason.find("no answer to --check-config"), std::string::npos) << check.reason;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(ConfigCheck, AMissingExecutableIsNamed) {
  ProcessSpec spec;
  spec.name = "ghost";
  spec.executable = "walk_no_such_program";
  const auto check = check_config(spec);
  EXPECT_FALSE(check.ok);
  EXPECT_NE(check.reason.find("cannot start walk_no_such_program"), std::string::npos) << check.reason;
}
