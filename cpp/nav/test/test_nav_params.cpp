#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../ros/nav_params.hpp"

namespace leader_follower {
namespace nav {
namespace {

using Value = XmlRpc::XmlRpcValue;

// A YAML document as the parameter server holds it after `rosparam load`.
Value toValue(const YAML::Node& node) {
  Value v;
  if (node.IsMap()) {
    for (const auto& item : node) v[item.first.as<std::string>()] = toValue(item.second);
  } else if (node.IsSequence()) {
    v.setSize(static_cast<int>(node.size()));
    for (size_t i = 0; i < node.size(); ++i) v[static_cast<int>(i)] = toValue(node[i]);
  } else if (node.Tag() == "!") {
    v = node.as<std::string>();
  } else {
    bool b = false;
    int i = 0;
    double d = 0.0;
    if (YAML::convert<bool>::decode(node, b))
      v = b;
    else if (YAML::convert<int>::decode(node, i))
      v = i;
    else if (YAML::convert<double>::decode(node, d))
      v = d;
    else
      v = node.as<std::string>();
  }
  return v;
}

// rosparam load's merge: structs member by member, anything else replaced.
void merge(Value& target, const Value& from) {
  for (auto it = from.begin(); it != from.end(); ++it) {
    if (it->second.getType() == Value::TypeStruct && target.hasMember(it->first) &&
        target[it->first].getType() == Value::TypeStruct)
      merge(target[it->first], it->second);
    else
      target[it->first] = it->second;
  }
}

Value parse(const std::string& yaml) { return toValue(YAML::Load(yaml)); }

MoveBaseParams read(const Value& tree) {
  return readMoveBaseParams(tree, "/leader/move_base", "leader_tf/base_footprint");
}

std::vector<std::string> containing(const std::vector<std::string>& lines,
                                    const std::string& text) {
  std::vector<std::string> out;
  std::copy_if(lines.begin(), lines.end(), std::back_inserter(out),
               [&](const std::string& line) { return line.find(text) != std::string::npos; });
  return out;
}

TEST(NavParams, AnUnknownNameGetsExactlyOneWarning) {
  const MoveBaseParams p = read(parse(R"(
    controler_frequency: 5.0
    base_local_planner: dwa_local_planner/DWAPlannerROS
    DWAPlannerROS: {max_vel_x: 0.2, max_vel_xx: 0.3}
    global_costmap: {inflation_radius: 0.5, inflation_radiuss: 0.4}
  )"));
  for (const char* name :
       {"~controler_frequency", "~DWAPlannerROS/max_vel_xx", "~global_costmap/inflation_radiuss"}) {
    const auto lines = containing(p.warnings, name);
    ASSERT_EQ(lines.size(), 1u) << name;
    EXPECT_NE(lines[0].find("unknown parameter"), std::string::npos) << lines[0];
  }
  EXPECT_EQ(containing(p.warnings, "unknown parameter").size(), 3u);
  EXPECT_DOUBLE_EQ(p.controller.max_vel_x, 0.2);
  EXPECT_DOUBLE_EQ(p.costmap.inflation_radius, 0.5);
}

TEST(NavParams, NamesWithoutEffectAreListedInOneLine) {
  const MoveBaseParams p = read(parse(R"(
    base_local_planner: dwa_local_planner/DWAPlannerROS
    DWAPlannerROS: {path_distance_bias: 32.0, occdist_scale: 0.02}
    global_costmap: {update_frequency: 5.0}
  )"));
  const auto lines = containing(p.warnings, "without effect");
  ASSERT_EQ(lines.size(), 1u);
  for (const char* name : {"~DWAPlannerROS/path_distance_bias", "~DWAPlannerROS/occdist_scale",
                           "~global_costmap/update_frequency"})
    EXPECT_NE(lines[0].find(name), std::string::npos) << name << " in " << lines[0];
  EXPECT_EQ(lines[0].find("local_costmap/update_frequency"), std::string::npos);  // not set
  EXPECT_TRUE(containing(p.warnings, "unknown parameter").empty());
}

TEST(NavParams, AnotherPlannersNamespaceGetsOneNotReadLine) {
  const MoveBaseParams p = read(parse(R"(
    base_local_planner: dwa_local_planner/DWAPlannerROS
    DWAPlannerROS: {max_vel_x: 0.18}
    TrajectoryPlannerROS: {max_vel_x: 0.3, acc_lim_th: 2.0}
  )"));
  const auto lines = containing(p.warnings, "TrajectoryPlannerROS");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0],
            "parameters under ~TrajectoryPlannerROS/ are not read (base_local_planner is "
            "dwa_local_planner/DWAPlannerROS): ~TrajectoryPlannerROS/acc_lim_th, "
            "~TrajectoryPlannerROS/max_vel_x");
  EXPECT_TRUE(containing(p.warnings, "unknown parameter").empty());
  EXPECT_DOUBLE_EQ(p.controller.max_vel_x, 0.18);
}

TEST(NavParams, TheCourseStyleFilesHaveNoUnknownName) {
  const std::string dir = std::string(LF_SOURCE_DIR) + "/test/fixtures/course_params/";
  const auto file = [&](const std::string& name) { return toValue(YAML::LoadFile(dir + name)); };
  Value tree = parse("base_local_planner: dwa_local_planner/DWAPlannerROS");
  tree["global_costmap"] = file("costmap_common_params_leader.yaml");
  tree["local_costmap"] = file("costmap_common_params_leader.yaml");
  for (const char* name : {"local_costmap_params_leader.yaml", "global_costmap_params_leader.yaml",
                           "dwa_local_planner_params_leader.yaml", "move_base_params.yaml"})
    merge(tree, file(name));
  const MoveBaseParams p = read(tree);
  EXPECT_TRUE(containing(p.warnings, "unknown parameter").empty())
      << containing(p.warnings, "unknown parameter")[0];
  EXPECT_DOUBLE_EQ(p.controller.max_vel_x, 0.18);
  EXPECT_DOUBLE_EQ(p.navigator.planner_patience, 1.5);
}

TEST(NavParams, AValueOfTheWrongTypeNamesTheWholeParameter) {
  try {
    read(parse("TrajectoryPlannerROS: {max_vel_x: fast}"));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/leader/move_base/TrajectoryPlannerROS/max_vel_x"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
