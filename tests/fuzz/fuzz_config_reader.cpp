// Fuzz target: YAML text -> ConfigReader::load (from a file, as every node does) and its accessors.
// Lines "#set KEY=VALUE" (YAML comments, so the file stays the same YAML) become --set overrides.
// Allowed outcome for bad input: walk::config::ConfigError. Anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_files.hpp"
#include "walk_config/config_reader.hpp"

namespace {

using walk::config::ConfigError;
using walk::config::ConfigReader;

template <class F>
void attempt(F&& f) {
  try {
    f();
  } catch (const ConfigError&) {
  }
}

// Reads every key of `cfg` as a node would: with the accessors that fit the value, plus one that
// does not (each accessor is tried on every kind of value somewhere in the corpus, and exceptions
// are slow under ASan), down to `depth` levels.
void read_all(const ConfigReader& cfg, const YAML::Node& node, int depth) {
  if (depth > 8 || !node.IsMap()) return;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
    const YAML::Node value = item.second;
    (void)cfg.has_section(key);
    if (value.IsMap()) {
      attempt([&] { cfg.number(key, -1e9, 1e9); });
      attempt([&] {
        const ConfigReader sub = cfg.section(key);
        read_all(sub, value, depth + 1);
        sub.finish();
      });
    } else if (value.IsSequence()) {
      attempt([&] { cfg.text(key); });
      attempt([&] { cfg.numbers(key, value.size(), -10.0, 10.0); });
      attempt([&] { cfg.texts_or(key, {}); });
      attempt([&] {
        const auto items = cfg.sections(key);
        for (std::size_t i = 0; i < items.size() && i < value.size(); ++i) {  // a repeated key: other sizes
          read_all(items[i], value[i], depth + 1);
          items[i].finish();
        }
      });
    } else {
      attempt([&] { cfg.section(key); });
      attempt([&] { cfg.number_or(key, 0.0, -1e9, 1e9); });
      attempt([&] { cfg.integer_or(key, 1, -1000, 1000); });
      attempt([&] { cfg.flag_or(key, false); });
      attempt([&] { cfg.text_or(key, "x"); });
      attempt([&] { cfg.choice(key, {"lockstep", "realtime", "zstd"}); });
      attempt([&] { cfg.numbers(key, 3, -10.0, 10.0); });
    }
  }
  attempt([&] { cfg.number("missing_key", 0.0, 1.0); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<walk::config::Override> overrides;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#set ", 0) != 0) continue;
    attempt([&] { overrides.push_back(walk::config::parse_override(line.substr(5))); });
  }
  const std::string path = walk_fuzz::write_scratch("config.yaml", data, size);
  try {
    const ConfigReader cfg = ConfigReader::load(path, overrides);
    // A fresh reader on the same tree: accessors mark keys read on it only.
    const ConfigReader strict = ConfigReader::load(path, overrides);
    attempt([&] { strict.finish(); });
    YAML::Node tree = YAML::LoadFile(path);  // the same tree, to know which keys there are
    walk::config::apply_overrides(tree, overrides, path);
    read_all(cfg, tree, 0);
    attempt([&] { cfg.finish(); });
  } catch (const ConfigError&) {
  }
  return 0;
}
