#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include "leader_follower/vision/detector.hpp"

namespace leader_follower {
namespace vision {
namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(separator, start);
    parts.push_back(trim(s.substr(start, end - start)));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

int parseId(const std::string& text, const std::string& parameter, const std::string& element) {
  size_t used = 0;
  int id = -1;
  try {
    id = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || id < 0)
    throw std::invalid_argument(parameter + ": '" + element + "' is not an id or a range of ids");
  return id;
}

// "7" or "3-9" (inclusive) into first and last.
void parseRange(const std::string& text, const std::string& parameter, int* first, int* last) {
  const std::vector<std::string> ends = split(text, '-');
  if (ends.size() == 1) {
    *first = *last = parseId(ends[0], parameter, text);
  } else if (ends.size() == 2) {
    *first = parseId(ends[0], parameter, text);
    *last = parseId(ends[1], parameter, text);
    if (*last < *first)
      throw std::invalid_argument(parameter + ": range '" + text + "' ends before it starts");
  } else {
    throw std::invalid_argument(parameter + ": '" + text + "' is not an id or a range of ids");
  }
}

}  // namespace

std::set<int> parseIgnoreFiducials(const std::string& text) {
  std::set<int> ids;
  if (trim(text).empty()) return ids;
  for (const std::string& element : split(text, ',')) {
    if (element.empty()) continue;
    int first = 0, last = 0;
    parseRange(element, "ignore_fiducials", &first, &last);
    for (int id = first; id <= last; ++id) ids.insert(id);
  }
  return ids;
}

std::map<int, double> parseFiducialLenOverride(const std::string& text) {
  std::map<int, double> lengths;
  if (trim(text).empty()) return lengths;
  for (const std::string& element : split(text, ',')) {
    if (element.empty()) continue;
    const std::vector<std::string> parts = split(element, ':');
    if (parts.size() != 2)
      throw std::invalid_argument("fiducial_len_override: '" + element +
                                  "' is not 'id: length' or 'first-last: length'");
    int first = 0, last = 0;
    parseRange(parts[0], "fiducial_len_override", &first, &last);
    size_t used = 0;
    double length = 0.0;
    try {
      length = std::stod(parts[1], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (parts[1].empty() || used != parts[1].size() || !(length > 0.0))
      throw std::invalid_argument("fiducial_len_override: length '" + parts[1] + "' in '" +
                                  element + "' must be a positive number of metres");
    for (int id = first; id <= last; ++id) lengths[id] = length;
  }
  return lengths;
}

}  // namespace vision
}  // namespace leader_follower
