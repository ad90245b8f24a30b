#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "leader_follower/nav/make_plan.hpp"
#include "leader_follower/nav/navigator.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace leader_follower {
namespace nav {
namespace {

const std::string kHouse = std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml";

class NavigatorTest : public ::testing::Test {
 protected:
  NavigatorTest()
      : costmap_(loadOccupancyMap(kHouse), {}),
        navigator_(&costmap_, PlannerParams(), ControllerParams(), NavigatorParams()) {}

  // Runs control cycles until the navigator stops serving or `seconds` pass.
  NavStep runFor(double seconds) {
    NavStep step;
    for (double end = now_ + seconds; now_ < end; now_ += 0.1) {
      step = navigator_.update(pose_, now_, 0.1);
      if (!navigator_.active()) return step;
      pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
    }
    return step;
  }

  Costmap costmap_;
  Navigator navigator_;
  Pose2D pose_{2.0, 2.5, 0.0};
  double now_ = 0.0;
};

TEST_F(NavigatorTest, ReachesTheGoal) {
  ASSERT_EQ(navigator_.start(pose_, {-1.0, 1.0, -M_PI / 2}, now_), "");
  const NavStep step = runFor(120.0);
  EXPECT_EQ(step.state, NavState::kSucceeded);
  EXPECT_LT(std::hypot(pose_.x + 1.0, pose_.y - 1.0), 0.1);
  EXPECT_EQ(step.cmd.v, 0.0);
}

TEST_F(NavigatorTest, ANewGoalWhileMovingKeepsTheRobotMoving) {
  ASSERT_EQ(navigator_.start(pose_, {-1.0, 1.0, 0.0}, now_), "");
  runFor(6.0);
  ASSERT_TRUE(navigator_.active());
  const double v_before = navigator_.controller().lastCommand().v;
  ASSERT_GT(v_before, 0.1);
  // The follower re-sends a goal a little farther along: planning again must not stop it.
  ASSERT_EQ(navigator_.start(pose_, {-1.2, 1.0, 0.0}, now_), "");
  const NavStep step = navigator_.update(pose_, now_, 0.1);
  EXPECT_GT(step.cmd.v, 0.5 * v_before);
  EXPECT_EQ(runFor(120.0).state, NavState::kSucceeded);
}

TEST_F(NavigatorTest, RefusedGoalsGiveTheReason) {
  EXPECT_EQ(navigator_.start(pose_, {40.0, 0.0, 0.0}, now_), "goal is outside the map");
  EXPECT_FALSE(navigator_.active());
}

TEST_F(NavigatorTest, BlockedRobotRecoversThenAborts) {
  NavigatorParams params;
  params.controller_patience = 1.0;
  params.planner_patience = 1.0;
  Navigator navigator(&costmap_, PlannerParams(), ControllerParams(), params);
  ASSERT_EQ(navigator.start(pose_, {3.5, 2.5, 0.0}, now_), "");
  // Laser obstacles all around the robot, re-seen every cycle (it cannot escape).
  std::vector<Costmap::Beam> ring;
  for (double a = 0.0; a < 2 * M_PI; a += 0.05)
    ring.push_back({{pose_.x + 0.35 * std::cos(a), pose_.y + 0.35 * std::sin(a)}, true});
  bool cleared = false, rotated = false;
  NavStep step;
  for (int i = 0; i < 600 && navigator.active(); ++i, now_ += 0.1) {
    costmap_.updateLaser({pose_.x, pose_.y}, ring);
    step = navigator.update(pose_, now_, 0.1);
    cleared = cleared || step.text.find("conservative_reset") != std::string::npos;
    rotated = rotated || step.text.find("rotate_recovery") != std::string::npos;
    pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
  }
  EXPECT_TRUE(cleared);
  EXPECT_TRUE(rotated);
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_NE(step.text.find("even after the recovery behaviours"), std::string::npos) << step.text;
}

TEST_F(NavigatorTest, AGoalInAnObstacleIsAbortedOnlyAfterPatienceAndRecoveries) {
  const double t0 = now_;
  ASSERT_EQ(navigator_.start(pose_, {4.725, 1.975, 0.0}, now_), "");  // an occupied map cell
  EXPECT_EQ(navigator_.state(), NavState::kPlanning);
  std::vector<std::string> recoveries;
  NavStep step;
  for (; navigator_.active() && now_ < t0 + 120.0; now_ += 0.1) {
    step = navigator_.update(pose_, now_, 0.1);
    if (step.text.rfind("recovery: ", 0) == 0) recoveries.push_back(step.text);
    EXPECT_EQ(step.cmd.v, 0.0);  // planning and recovering stand still (rotations turn)
    pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
  }
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_NE(step.text.find("goal is in an obstacle"), std::string::npos) << step.text;
  EXPECT_NE(step.text.find("planner_patience"), std::string::npos) << step.text;
  // move_base's default list, each followed by planner_patience of planning again.
  ASSERT_EQ(recoveries.size(), 4u);
  EXPECT_NE(recoveries[0].find("conservative_reset"), std::string::npos);
  EXPECT_NE(recoveries[1].find("rotate_recovery"), std::string::npos);
  EXPECT_NE(recoveries[2].find("aggressive_reset"), std::string::npos);
  EXPECT_GT(now_ - t0, 5 * 5.0);
}

// A planner whose answer the test sets, and a controller that drives straight on.
class FakePlanner : public GlobalPlanner {
 public:
  PlanResult plan(const Point2D& start, const Point2D& goal) override {
    ++calls;
    PlanResult r;
    r.ok = ok;
    if (ok)
      r.path = {start, goal};
    else
      r.error = "goal is in an obstacle";
    return r;
  }
  bool pathClear(const Path&, size_t) const override { return true; }
  std::string describe() const override { return "fake"; }
  bool ok = false;
  int calls = 0;
};

class FakeController : public LocalPlanner {
 public:
  void setPlan(const Path&, double) override {}
  ControlOutput compute(const Pose2D&, double) override {
    ControlOutput out;
    out.status = status;
    out.cmd = status == ControlStatus::kBlocked ? Twist{} : cmd;
    last = out.cmd;
    return out;
  }
  void resetVelocity(const Twist& current) override { last = current; }
  Twist stop(double) override { return last = {}; }
  Twist rotate(const Pose2D&, double w, double) override { return last = {0.0, w}; }
  size_t progress() const override { return 0; }
  const Twist& lastCommand() const override { return last; }
  double maxRotationalVelocity() const override { return 1.0; }
  double simTime() const override { return 1.0; }
  ControlStatus status = ControlStatus::kFollowing;
  Twist cmd{0.2, 0.0};
  Twist last;
};

class StateMachineTest : public ::testing::Test {
 protected:
  StateMachineTest() : costmap_(loadOccupancyMap(kHouse), {}) {}

  Navigator& make(const NavigatorParams& params) {
    auto planner = std::make_unique<FakePlanner>();
    auto controller = std::make_unique<FakeController>();
    planner_ = planner.get();
    controller_ = controller.get();
    navigator_ =
        std::make_unique<Navigator>(&costmap_, std::move(planner), std::move(controller), params);
    return *navigator_;
  }
  // Cycles of 0.1 s until the goal ends or `seconds` pass; the time it ended.
  double runUntilDone(double seconds, NavStep* last, std::vector<NavState>* states = nullptr) {
    for (double end = now_ + seconds; now_ < end; now_ += 0.1) {
      *last = navigator_->update(pose_, now_, 0.1);
      if (states && (states->empty() || states->back() != last->state))
        states->push_back(last->state);
      if (!navigator_->active()) return now_;
      pose_ = integrateUnicycle(pose_, last->cmd, 0.1);
    }
    return now_;
  }

  Costmap costmap_;
  FakePlanner* planner_ = nullptr;
  FakeController* controller_ = nullptr;
  std::unique_ptr<Navigator> navigator_;
  Pose2D pose_{2.0, 2.5, 0.0};
  double now_ = 100.0;
};

TEST_F(StateMachineTest, PlanningGivesUpAfterPlannerPatienceWithoutRecovery) {
  NavigatorParams params;
  params.planner_patience = 3.2;
  params.planner_frequency = 2.0;
  params.recovery_behavior_enabled = false;
  Navigator& nav = make(params);
  ASSERT_EQ(nav.start(pose_, {3.0, 2.5, 0.0}, now_), "");
  NavStep step;
  const double t0 = now_;
  const double end = runUntilDone(20.0, &step);
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_GT(end - t0, 3.2);
  EXPECT_LT(end - t0, 3.5 + 0.05);  // the first failed plan after the patience ran out
  EXPECT_NE(step.text.find("recovery behaviours disabled"), std::string::npos) << step.text;
  EXPECT_EQ(planner_->calls, 8);  // at 2 Hz: at 0, 0.5, ... 3.5 s
}

TEST_F(StateMachineTest, MaxPlanningRetriesEndsPlanningBeforePatience) {
  NavigatorParams params;
  params.planner_patience = 30.0;
  params.planner_frequency = 0.0;  // plan every cycle while planning
  params.max_planning_retries = 3;
  params.recovery_behavior_enabled = false;
  Navigator& nav = make(params);
  ASSERT_EQ(nav.start(pose_, {3.0, 2.5, 0.0}, now_), "");
  NavStep step;
  const double t0 = now_;
  EXPECT_LT(runUntilDone(20.0, &step) - t0, 0.45);
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_EQ(planner_->calls, 4);
}

TEST_F(StateMachineTest, APlanFoundDuringPlanningStartsControlling) {
  NavigatorParams params;
  params.planner_frequency = 1.0;
  Navigator& nav = make(params);
  ASSERT_EQ(nav.start(pose_, {3.0, 2.5, 0.0}, now_), "");
  NavStep step = nav.update(pose_, now_ += 0.1, 0.1);
  EXPECT_EQ(step.state, NavState::kPlanning);
  EXPECT_EQ(step.cmd.v, 0.0);
  planner_->ok = true;
  std::vector<NavState> states;
  runUntilDone(1.0, &step, &states);
  EXPECT_EQ(states.back(), NavState::kControlling);
  EXPECT_DOUBLE_EQ(step.cmd.v, 0.2);
}

TEST_F(StateMachineTest, ControllerPatienceThenEachRecoveryThenAbort) {
  NavigatorParams params;
  params.controller_patience = 2.0;
  params.oscillation_timeout = 0.0;
  Navigator& nav = make(params);
  planner_->ok = true;
  ASSERT_EQ(nav.start(pose_, {3.0, 2.5, 0.0}, now_), "");
  controller_->status = ControlStatus::kBlocked;
  NavStep step;
  std::vector<NavState> states;
  const double t0 = now_;
  std::vector<std::string> texts;
  for (; nav.active() && now_ < t0 + 120.0; now_ += 0.1) {
    step = nav.update(pose_, now_, 0.1);
    if (states.empty() || states.back() != step.state) states.push_back(step.state);
    if (!step.text.empty()) texts.push_back(step.text);
    pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
  }
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_NE(step.text.find("controller_patience"), std::string::npos) << step.text;
  EXPECT_NE(
      step.text.find("conservative_reset, rotate_recovery, aggressive_reset, rotate_recovery"),
      std::string::npos)
      << step.text;
  ASSERT_GE(texts.size(), 4u);
  EXPECT_NE(texts[1].find("rotate_recovery"), std::string::npos);
  // controlling -> clearing -> planning -> controlling ... four times, then aborted.
  EXPECT_EQ(std::count(states.begin(), states.end(), NavState::kClearing), 4);
  // Four rounds of controller_patience, two full turns at 1 rad/s.
  EXPECT_GT(now_ - t0, 5 * 2.0 + 2 * 2 * M_PI);
}

TEST_F(StateMachineTest, NoProgressForOscillationTimeoutRecovers) {
  NavigatorParams params;
  params.oscillation_timeout = 3.0;
  params.oscillation_distance = 0.5;
  params.clearing_rotation_allowed = false;
  Navigator& nav = make(params);
  planner_->ok = true;
  controller_->cmd = {0.0, 0.5};  // turning on the spot for ever
  ASSERT_EQ(nav.start(pose_, {3.0, 2.5, 0.0}, now_), "");
  NavStep step;
  const double t0 = now_;
  const double end = runUntilDone(60.0, &step);
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_NE(step.text.find("oscillating"), std::string::npos) << step.text;
  // Two resets, each followed by another oscillation_timeout.
  EXPECT_NEAR(end - t0, 3 * 3.0, 0.35);
}

TEST_F(StateMachineTest, MovingAgainResetsTheWatchdog) {
  NavigatorParams params;
  params.oscillation_timeout = 3.0;
  params.oscillation_distance = 0.5;
  Navigator& nav = make(params);
  planner_->ok = true;
  ASSERT_EQ(nav.start(pose_, {9.0, 2.5, 0.0}, now_), "");
  NavStep step;
  runUntilDone(10.0, &step);  // 0.2 m/s: 0.5 m every 2.5 s
  EXPECT_EQ(step.state, NavState::kControlling);
  EXPECT_TRUE(nav.active());
}

TEST(Plugins, MoveBaseNamesMapToTheImplementationsAndUnknownOnesAreRefused) {
  Costmap costmap(loadOccupancyMap(kHouse), {});
  EXPECT_NE(makeGlobalPlanner("navfn/NavfnROS", costmap, PlannerParams()), nullptr);
  EXPECT_NE(makeGlobalPlanner("global_planner/GlobalPlanner", costmap, PlannerParams()), nullptr);
  EXPECT_NE(makeLocalPlanner("dwa_local_planner/DWAPlannerROS", costmap, ControllerParams()),
            nullptr);
  EXPECT_NE(makeLocalPlanner("TrajectoryPlannerROS", costmap, ControllerParams()), nullptr);
  try {
    makeLocalPlanner("teb_local_planner/TebLocalPlannerROS", costmap, ControllerParams());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("teb_local_planner/TebLocalPlannerROS"),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("dwa_local_planner/DWAPlannerROS"), std::string::npos);
  }
  EXPECT_THROW(makeRecovery({"slow", "move_slow_and_clear/MoveSlowAndClear"}, &costmap, nullptr),
               std::invalid_argument);
  EXPECT_EQ(defaultRecoveries(1.0, 0.3, false).size(), 2u);
}

TEST(MakePlan, ToleranceFindsAPlanNextToAnOccupiedGoal) {
  Costmap costmap(loadOccupancyMap(kHouse), {});
  OmplPlanner planner(costmap, PlannerParams());
  const Point2D start{2.0, 2.5}, goal{4.725, 1.975};
  EXPECT_FALSE(planWithinTolerance(planner, costmap, start, goal, 0.0).ok);
  const PlanResult result = planWithinTolerance(planner, costmap, start, goal, 0.5);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_LE(std::hypot(result.path.back().x - goal.x, result.path.back().y - goal.y), 0.5 + 1e-6);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
