#include "walk_config/config_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace walk::config {
namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a mapping";
}

std::string range_text(double min, double max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

}  // namespace

ConfigReader ConfigReader::load(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  // A directory opens, then its first read throws std::ios_base::failure (found by fuzzing).
  std::error_code error;  // the non-throwing form: only a directory is refused here
  if (std::filesystem::is_directory(path, error)) throw ConfigError(path + ": is a directory, expected a YAML file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  } catch (const std::ios_base::failure& e) {
    throw ConfigError(path + ": cannot read the file: " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(path + ": expected a mapping at the top level, got " + describe(root));
  apply_overrides(root, overrides, path);
  return ConfigReader(root, path);
}

ConfigReader::ConfigReader(const YAML::Node& node, std::string file, std::string key_path)
    : node_(node),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      read_keys_(std::make_shared<std::set<std::string>>()) {}

std::string ConfigReader::path_of(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void ConfigReader::fail(const std::string& key, const std::string& expected, const YAML::Node& got) const {
  throw ConfigError(file_ + ": " + path_of(key) + ": expected " + expected + ", got " + describe(got));
}

bool ConfigReader::has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node ConfigReader::get(const std::string& key) const {
  read_keys_->insert(key);
  YAML::Node value = node_[key];
  if (!value.IsDefined()) throw ConfigError(file_ + ": " + path_of(key) + ": missing (required key)");
  return value;
}

double ConfigReader::number(const std::string& key, double min, double max) const {
  const YAML::Node value = get(key);
  const std::string expected = "a number in " + range_text(min, max);
  double x = 0.0;
  try {
    if (!value.IsScalar()) fail(key, expected, value);
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, expected, value);
  }
  if (!std::isfinite(x) || x < min || x > max) fail(key, expected, value);
  return x;
}

double ConfigReader::number_or(const std::string& key, double fallback, double min, double max) const {
  read_keys_->insert(key);
  return has(key) ? number(key, min, max) : fallback;
}

int ConfigReader::integer(const std::string& key, int min, int max) const {
  const YAML::Node value = get(key);
  const std::string expected = "an integer in " + range_text(min, max);
  long long x = 0;
  try {
    if (!value.IsScalar()) fail(key, expected, value);
    x = value.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, expected, value);
  }
  if (x < min || x > max) fail(key, expected, value);
  return static_cast<int>(x);
}

int ConfigReader::integer_or(const std::string& key, int fallback, int min, int max) const {
  read_keys_->insert(key);
  return has(key) ? integer(key, min, max) : fallback;
}

bool ConfigReader::flag(const std::string& key) const {
  const YAML::Node value = get(key);
  // 1 and 0 too: a flag parameter is a number over DDS, and `walkctl param dump` writes it so.
  if (value.IsScalar() && (value.Scalar() == "1" || value.Scalar() == "0")) return value.Scalar() == "1";
  try {
    if (value.IsScalar()) return value.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, "true or false (or 1 / 0)", value);
}

bool ConfigReader::flag_or(const std::string& key, bool fallback) const {
  read_keys_->insert(key);
  return has(key) ? flag(key) : fallback;
}

std::string ConfigReader::text(const std::string& key) const {
  const YAML::Node value = get(key);
  if (!value.IsScalar()) fail(key, "a string", value);
  return value.Scalar();
}

std::string ConfigReader::text_or(const std::string& key, const std::string& fallback) const {
  read_keys_->insert(key);
  return has(key) ? text(key) : fallback;
}

std::string ConfigReader::choice(const std::string& key, const std::vector<std::string>& choices) const {
  std::string value = text(key);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string expected = "one of";
  for (const auto& c : choices) expected += " " + c;
  fail(key, expected, node_[key]);
}

std::string ConfigReader::choice_or(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& choices) const {
  read_keys_->insert(key);
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> ConfigReader::numbers(const std::string& key, std::size_t count, double min, double max) const {
  const YAML::Node value = get(key);
  const std::string expected = "a list of " + std::to_string(count) + " numbers in " + range_text(min, max);
  if (!value.IsSequence() || value.size() != count) fail(key, expected, value);
  std::vector<double> out;
  for (const auto& item : value) {
    double x = 0.0;
    try {
      x = item.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, expected, item);
    }
    if (!std::isfinite(x) || x < min || x > max) fail(key, expected, item);
    out.push_back(x);
  }
  return out;
}

std::vector<std::string> ConfigReader::texts_or(const std::string& key,
                                                const std::vector<std::string>& fallback) const {
  read_keys_->insert(key);
  if (!has(key)) return fallback;
  const YAML::Node value = node_[key];
  if (!value.IsSequence()) fail(key, "a list of strings", value);
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar()) fail(key, "a list of strings", item);
    out.push_back(item.Scalar());
  }
  return out;
}

bool ConfigReader::has_section(const std::string& key) const { return has(key) && node_[key].IsMap(); }

ConfigReader ConfigReader::section(const std::string& key) const {
  const YAML::Node value = get(key);
  if (!value.IsMap()) fail(key, "a mapping", value);
  return ConfigReader(value, file_, path_of(key));
}

std::vector<ConfigReader> ConfigReader::sections(const std::string& key) const {
  const YAML::Node value = get(key);
  if (!value.IsSequence()) fail(key, "a list of mappings", value);
  std::vector<ConfigReader> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    if (!value[i].IsMap()) fail(item_key, "a mapping", value[i]);
    out.emplace_back(value[i], file_, path_of(item_key));
  }
  return out;
}

void ConfigReader::finish() const {
  std::string unknown;
  std::set<std::string> seen;
  for (const auto& item : node_) {
    // A key that is not text (`[a, b]: 1`) can never have been read; as<std::string>() would throw.
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : describe(item.first) + " as a key";
    // yaml-cpp keeps both of two equal keys and node[key] reads the first: the second would be ignored.
    if (!seen.insert(key).second) throw ConfigError(file_ + ": " + path_of(key) + ": given twice");
    if (!read_keys_->count(key)) unknown += (unknown.empty() ? "" : ", ") + path_of(key);
  }
  if (!unknown.empty()) throw ConfigError(file_ + ": unknown key(s): " + unknown);
}

}  // namespace walk::config
