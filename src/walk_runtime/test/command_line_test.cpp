#include <gtest/gtest.h>

#include <stdexcept>

#include "walk_runtime/command_line.hpp"

namespace {

struct Parsed {
  std::optional<int> exit_code;
  double rate_hz = 200.0;
};

Parsed parse(std::vector<const char*> argv) {
  Parsed out;
  CLI::App app("test app", "walk_test");
  walk::runtime::set_up_command_line(app);
  app.add_option("--rate", out.rate_hz, "rate [Hz]")->check(walk::runtime::number_above(0.0));
  out.exit_code = walk::runtime::parse_command_line(app, static_cast<int>(argv.size()), argv.data());
  return out;
}

TEST(CommandLine, NumbersAreParsedAndChecked) {
  EXPECT_FALSE(parse({"walk_test", "--rate", "500"}).exit_code.has_value());
  EXPECT_DOUBLE_EQ(parse({"walk_test", "--rate", "500"}).rate_hz, 500.0);
  EXPECT_EQ(parse({"walk_test", "--rate", "abc"}).exit_code, 2);
  EXPECT_EQ(parse({"walk_test", "--rate", "-1"}).exit_code, 2);
  EXPECT_EQ(parse({"walk_test", "--bogus"}).exit_code, 2);
}

TEST(CommandLine, FiniteNumbersAndOverridesAreChecked) {
  EXPECT_EQ(walk::runtime::finite_number()("nan"), "expected a number >= -1.79769e+308, got 'nan'");
  EXPECT_EQ(walk::runtime::finite_number()("-3.5"), "");
  EXPECT_EQ(walk::runtime::config_override()("gains.kp=1"), "");
  EXPECT_FALSE(walk::runtime::config_override()("no_equals_sign").empty());
}

TEST(CommandLine, AParseCheckRefusesWithWhatTheParserThrows) {
  const CLI::Validator check = walk::runtime::parse_check([](const std::string& text) {
    if (text != "ok") throw std::invalid_argument("not ok: " + text);
  });
  EXPECT_EQ(check("ok"), "");
  EXPECT_EQ(check("bad"), "not ok: bad");
}

TEST(CommandLine, ErrorsNameTheProgramAndTheOption) {
  testing::internal::CaptureStderr();
  parse({"walk_test", "--rate", "abc"});
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("walk_test: error: "), std::string::npos) << err;
  EXPECT_NE(err.find("--rate"), std::string::npos) << err;
  EXPECT_NE(err.find("expected a number > 0, got 'abc'"), std::string::npos) << err;
  EXPECT_NE(err.find("Run with --help for more information."), std::string::npos) << err;
}

TEST(CommandLine, HelpShowsOptionsWithDefaultsAndVersionPrintsTheProgram) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(parse({"walk_test", "--help"}).exit_code, 0);
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("--rate"), std::string::npos) << help;
  EXPECT_NE(help.find("200"), std::string::npos) << help;  // the default
  EXPECT_NE(help.find("--version"), std::string::npos) << help;
  testing::internal::CaptureStdout();
  EXPECT_EQ(parse({"walk_test", "--version"}).exit_code, 0);
  const std::string version = testing::internal::GetCapturedStdout();
  EXPECT_EQ(version.rfind(std::string("walk_test ") + walk::runtime::version(), 0), 0u) << version;
}

}  // namespace
