// Fuzz target: launch files -> walk::tools::load_launch_file, with include: and args:.
// The input is up to three files separated by lines "#---": a.yaml (the one launched), b.yaml and
// c.yaml, written to a scratch directory, so includes, include cycles and args across files are
// reached. Lines "#arg NAME=VALUE" and "#set KEY=VALUE" become --arg and --set items.
// Every '/' and '\' of the input is read as '_': then no include path (even after $(var) substitution
// or a YAML escape) leaves the scratch directory, so the fuzzer never reads the machine's files.
// Allowed outcome for bad input: walk::config::ConfigError. Anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_files.hpp"
#include "walk_config/config_reader.hpp"
#include "walk_tools/launch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  for (char& c : text) c = c == '/' || c == '\\' ? '_' : c;
  std::vector<std::string> files(1);
  std::vector<walk::config::Override> overrides;
  walk::tools::LaunchArgs args;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#---", 0) == 0) {
      if (files.size() == 3) break;
      files.emplace_back();
      continue;
    }
    try {
      if (line.rfind("#set ", 0) == 0) overrides.push_back(walk::config::parse_override(line.substr(5)));
      if (line.rfind("#arg ", 0) == 0) args.insert(walk::tools::parse_launch_arg(line.substr(5)));
    } catch (const walk::config::ConfigError&) {
    }
    files.back() += line + "\n";
  }
  const char* const names[] = {"a.yaml", "b.yaml", "c.yaml"};
  std::string top;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string content = i < files.size() ? files[i] : std::string();
    const std::string path =
        walk_fuzz::write_scratch(names[i], reinterpret_cast<const std::uint8_t*>(content.data()), content.size());
    if (i == 0) top = path;
  }
  try {
    walk::tools::LaunchSpec spec = walk::tools::load_launch_file(top, overrides, args);
    for (const auto& process : spec.processes) (void)walk::tools::command_line(process);
    if (!spec.processes.empty()) walk::tools::start_inactive(spec, spec.processes.front().name);
    walk::tools::start_inactive(spec, "no such process");
  } catch (const walk::config::ConfigError&) {
  }
  return 0;
}
