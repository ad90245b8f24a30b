#include "leader_follower/core/strict_yaml.hpp"

#include <cmath>
#include <sstream>

#include "leader_follower/core/config_error.hpp"

namespace leader_follower {

namespace {

// A value in flow style, cut after kShowLimit characters: a value built from YAML aliases
// can hold millions of items, and its message must still come at once.
constexpr size_t kShowLimit = 80;

void appendShown(const YAML::Node& node, std::string* out) {
  if (out->size() > kShowLimit) return;
  if (node.IsScalar()) {
    *out += node.Scalar();
  } else if (node.IsSequence() || node.IsMap()) {
    *out += node.IsMap() ? "{" : "[";
    bool first = true;
    for (const auto& entry : node) {
      if (out->size() > kShowLimit) {
        *out += ", ...";
        break;
      }
      if (!first) *out += ", ";
      first = false;
      if (node.IsMap()) {
        appendShown(entry.first, out);
        *out += ": ";
        appendShown(entry.second, out);
      } else {
        appendShown(entry, out);
      }
    }
    *out += node.IsMap() ? "}" : "]";
  }  // null: nothing, as YAML::Emitter shows it
}

}  // namespace

std::string StrictYaml::show(const YAML::Node& node) {
  if (!node || node.IsNull()) return "";
  if (node.IsScalar()) return node.Scalar();
  std::string out;
  appendShown(node, &out);
  return out;
}

void StrictYaml::fail(const std::string& path, const YAML::Node& value,
                      const std::string& reason) const {
  throw ConfigError(file_, path, show(value), reason);
}

void StrictYaml::expectMap(const YAML::Node& node, const std::string& path,
                           const std::set<std::string>& allowed) const {
  if (!node.IsMap()) fail(path.empty() ? "(file)" : path, node, "must be a mapping");
  std::set<std::string> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar())
      fail(path.empty() ? "(file)" : path, entry.first, "a key must be a name");
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) fail(join(path, key), YAML::Node(), "key given twice");
    if (!allowed.count(key)) {
      std::string known;
      for (const auto& name : allowed) known += (known.empty() ? "" : ", ") + name;
      fail(join(path, key), YAML::Node(), "unknown key (known: " + known + ")");
    }
  }
}

double StrictYaml::number(const YAML::Node& parent, const std::string& path, const std::string& key,
                          double fallback) const {
  const YAML::Node node = parent[key];
  if (!node) return fallback;
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
    fail(join(path, key), node, "must be a number");
  if (!std::isfinite(value)) fail(join(path, key), node, "must be finite");
  return value;
}

double StrictYaml::requiredNumber(const YAML::Node& parent, const std::string& path,
                                  const std::string& key) const {
  if (!parent[key]) fail(join(path, key), YAML::Node(), "missing key");
  return number(parent, path, key, 0.0);
}

int StrictYaml::integer(const YAML::Node& parent, const std::string& path, const std::string& key,
                        int fallback) const {
  const YAML::Node node = parent[key];
  if (!node) return fallback;
  int value = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, value))
    fail(join(path, key), node, "must be an integer");
  return value;
}

bool StrictYaml::boolean(const YAML::Node& parent, const std::string& path, const std::string& key,
                         bool fallback) const {
  const YAML::Node node = parent[key];
  if (!node) return fallback;
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    fail(join(path, key), node, "must be true or false");
  return value;
}

std::string StrictYaml::text(const YAML::Node& parent, const std::string& path,
                             const std::string& key, const std::string& fallback) const {
  const YAML::Node node = parent[key];
  if (!node) return fallback;
  if (!node.IsScalar() || node.Scalar().empty()) fail(join(path, key), node, "must be a string");
  return node.Scalar();
}

std::string StrictYaml::requiredText(const YAML::Node& parent, const std::string& path,
                                     const std::string& key) const {
  if (!parent[key]) fail(join(path, key), YAML::Node(), "missing key");
  return text(parent, path, key, "");
}

void StrictYaml::positive(const YAML::Node& parent, const std::string& path, const std::string& key,
                          double value) const {
  if (!(value > 0.0)) fail(join(path, key), parent[key], "must be > 0");
}

void StrictYaml::atLeast(const YAML::Node& parent, const std::string& path, const std::string& key,
                         double value, double low) const {
  if (value < low) {
    std::ostringstream reason;
    reason << "must be >= " << low;
    fail(join(path, key), parent[key], reason.str());
  }
}

void StrictYaml::atMost(const YAML::Node& parent, const std::string& path, const std::string& key,
                        double value, double high) const {
  if (value > high) {
    std::ostringstream reason;
    reason << "must be <= " << high;
    fail(join(path, key), parent[key], reason.str());
  }
}

}  // namespace leader_follower
