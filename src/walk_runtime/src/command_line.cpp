#include "walk_runtime/command_line.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <utility>

#ifndef WALK_VERSION
#define WALK_VERSION "unknown"
#endif

namespace walk::runtime {

const char* version() { return WALK_VERSION; }

void set_up_command_line(CLI::App& app) {
  app.set_version_flag("--version", app.get_name() + " " + version());
  app.get_formatter()->column_width(34);
  app.option_defaults()->always_capture_default();
}

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return command_line_error(app.get_name(), e.what());
  }
}

namespace {

CLI::Validator number_check(double min, bool inclusive) {
  std::ostringstream text_of_min;
  text_of_min << min;
  const std::string bound = std::string(inclusive ? ">= " : "> ") + text_of_min.str();
  return CLI::Validator(
      [=](const std::string& text) {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && *end == '\0' && std::isfinite(value);
        if (number && (inclusive ? value >= min : value > min)) return std::string();
        return "expected a number " + bound + ", got '" + text + "'";
      },
      "NUMBER " + bound);
}

}  // namespace

CLI::Validator number_at_least(double min) { return number_check(min, true); }
CLI::Validator finite_number() { return number_check(-std::numeric_limits<double>::max(), true); }

CLI::Validator number_above(double min) { return number_check(min, false); }

CLI::Validator parse_check(std::function<void(const std::string&)> parse) {
  return CLI::Validator(
      [parse = std::move(parse)](const std::string& text) {
        try {
          parse(text);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      },
      "");
}

CLI::Validator config_override() {
  return parse_check([](const std::string& text) { config::parse_override(text); });
}

CLI::Option* add_overrides_option(CLI::App& app, std::vector<config::Override>& out, const std::string& help) {
  return app
      .add_option_function<std::vector<std::string>>(
          "--set",
          [&out](const std::vector<std::string>& items) {
            for (const auto& item : items) out.push_back(config::parse_override(item));  // checked: cannot throw
          },
          help)
      ->check(config_override())
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

int command_line_error(const std::string& program, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\nRun with --help for more information.\n", program.c_str(), message.c_str());
  return 2;
}

}  // namespace walk::runtime
