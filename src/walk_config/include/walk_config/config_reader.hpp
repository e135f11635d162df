#pragma once
// Reads one YAML mapping with validation. Every error names the file, the full key path and what was
// expected, e.g.  config/gains.yaml: foot_force.kp: expected a number in [0, 0.001], got "abc".
// Every key must be read: finish() rejects the keys nobody asked for (typos do not pass silently).
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "walk_config/overrides.hpp"

namespace walk::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigReader {
 public:
  // Loads a file; the root must be a mapping. Throws ConfigError (file unreadable, bad YAML).
  // `overrides` (from --set) are applied before any validation.
  static ConfigReader load(const std::string& path, const std::vector<Override>& overrides = {});
  // Wraps an already parsed node (tests, overrides); `file` is only used in messages.
  ConfigReader(const YAML::Node& node, std::string file, std::string key_path = "");

  bool has(const std::string& key) const;
  double number(const std::string& key, double min, double max) const;
  double number_or(const std::string& key, double fallback, double min, double max) const;
  int integer(const std::string& key, int min, int max) const;
  int integer_or(const std::string& key, int fallback, int min, int max) const;
  bool flag(const std::string& key) const;
  bool flag_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // One of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  std::vector<double> numbers(const std::string& key, std::size_t count, double min, double max) const;
  std::vector<std::string> texts_or(const std::string& key, const std::vector<std::string>& fallback) const;
  ConfigReader section(const std::string& key) const;
  bool has_section(const std::string& key) const;
  // The items of a sequence of mappings.
  std::vector<ConfigReader> sections(const std::string& key) const;

  // Throws ConfigError naming every key of this mapping that no accessor read.
  void finish() const;

  const std::string& file() const { return file_; }
  std::string path_of(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected, const YAML::Node& got) const;

 private:
  YAML::Node get(const std::string& key) const;  // marks the key as read; throws if missing
  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::shared_ptr<std::set<std::string>> read_keys_;
};

}  // namespace walk::config
