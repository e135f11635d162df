#pragma once
// The command line every executable of the stack shares, on CLI11:
//   --help      usage and every option with its default, exit 0
//   --version   "PROGRAM VERSION", exit 0
//   an error    "PROGRAM: error: MESSAGE" and "Run with --help for more information." on stderr, exit 2
// Numbers are checked by their option's type and range (CLI11 names the option in the error).
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "walk_config/overrides.hpp"

namespace walk::runtime {

/// The project's version: the packages' version and, when built from a git clone, its commit.
const char* version();

/// Adds --version and the shared help format to an app made by the caller.
void set_up_command_line(CLI::App& app);

/// Parses argv. nullopt: go on; otherwise main returns this code now (0 after --help or --version,
/// which are printed, 2 after an error, printed in the shared shape).
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv);

/// Number checks with a readable error ("expected a number >= 0, got 'abc'"): the whole text a finite
/// number, at least (or above) the bound.
CLI::Validator number_at_least(double min);
CLI::Validator number_above(double min);
CLI::Validator finite_number();
/// Text that `parse` reads: accepted when it returns, refused with the message of what it throws. No
/// description of its own: the option's type name says the syntax (KEY=VALUE, NAME=VALUE).
CLI::Validator parse_check(std::function<void(const std::string&)> parse);
/// A `--set KEY=VALUE` item (config::parse_override's syntax), refused with its message.
CLI::Validator config_override();

/// The repeatable `--set KEY=VALUE` option (each item checked by config_override, then parsed into `out`).
CLI::Option* add_overrides_option(CLI::App& app, std::vector<config::Override>& out, const std::string& help);

/// Prints `message` in the shared error shape for `program`; returns 2, the exit code of usage errors.
int command_line_error(const std::string& program, const std::string& message);

}  // namespace walk::runtime
