#pragma once

#include <stdexcept>
#include <string>

namespace leader_follower {

// A file a user wrote is wrong. The message names the file, the key path and the value.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& value,
              const std::string& reason)
      : std::runtime_error(file + ": " + key + (value.empty() ? "" : " = '" + value + "'") + ": " +
                           reason),
        file_(file),
        key_(key) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

}  // namespace leader_follower
