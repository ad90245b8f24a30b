#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace leader_follower {

// Reads values out of one YAML file strictly: every error is a ConfigError naming the file,
// the key path (e.g. robots[1].pose.x) and the offending value.
class StrictYaml {
 public:
  explicit StrictYaml(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& path, const YAML::Node& value,
                         const std::string& reason) const;

  // The node must be a mapping whose keys are all in `allowed`.
  void expectMap(const YAML::Node& node, const std::string& path,
                 const std::set<std::string>& allowed) const;

  double number(const YAML::Node& parent, const std::string& path, const std::string& key,
                double fallback) const;
  double requiredNumber(const YAML::Node& parent, const std::string& path,
                        const std::string& key) const;
  int integer(const YAML::Node& parent, const std::string& path, const std::string& key,
              int fallback) const;
  bool boolean(const YAML::Node& parent, const std::string& path, const std::string& key,
               bool fallback) const;
  std::string text(const YAML::Node& parent, const std::string& path, const std::string& key,
                   const std::string& fallback) const;
  std::string requiredText(const YAML::Node& parent, const std::string& path,
                           const std::string& key) const;

  // Numeric range checks on an already read value of parent[key].
  void positive(const YAML::Node& parent, const std::string& path, const std::string& key,
                double value) const;
  void atLeast(const YAML::Node& parent, const std::string& path, const std::string& key,
               double value, double low) const;
  void atMost(const YAML::Node& parent, const std::string& path, const std::string& key,
              double value, double high) const;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string show(const YAML::Node& node);

 private:
  std::string file_;
};

}  // namespace leader_follower
