#include <chrono>
#include <thread>

#include "ros_conversions.hpp"
#include "simulator_ros.hpp"

namespace leader_follower {
namespace world {
namespace {

constexpr uint32_t kMaxStepTicks = 1000000;

template <typename Response>
bool answer(Response* res, const std::string& error, const std::string& done) {
  res->success = error.empty();
  res->message = error.empty() ? done : error;
  return true;
}

}  // namespace

bool SimulatorRos::onAttach(AttachObject::Request& req, AttachObject::Response& res) {
  auto lock = lockForCallback();
  const std::string error = world_->plates().attach(fromPlateMsg(req.plate));
  return answer(&res, error, "attached '" + req.plate.name + "' to " + req.plate.parent_frame);
}

bool SimulatorRos::onDetach(DetachObject::Request& req, DetachObject::Response& res) {
  auto lock = lockForCallback();
  return answer(&res, world_->plates().detach(req.name), "detached '" + req.name + "'");
}

bool SimulatorRos::onSetPose(SetRobotPose::Request& req, SetRobotPose::Response& res) {
  auto lock = lockForCallback();
  const int robot = world_->robotIndex(req.robot);
  if (robot < 0) return answer(&res, "unknown robot '" + req.robot + "'", "");
  const std::string error =
      world_->setRobotPose(static_cast<size_t>(robot), {req.pose.x, req.pose.y, req.pose.theta});
  return answer(&res, error.empty() ? "" : "cannot place '" + req.robot + "': " + error,
                "moved '" + req.robot + "'");
}

bool SimulatorRos::onStep(StepSimulation::Request& req, StepSimulation::Response& res) {
  auto lock = lockForCallback();
  if (!paused_) return answer(&res, "the simulation is running: call /world/pause first", "");
  if (req.ticks == 0 || req.ticks > kMaxStepTicks)
    return answer(&res,
                  "ticks = " + std::to_string(req.ticks) + ": must be in [1, " +
                      std::to_string(kMaxStepTicks) + "]",
                  "");
  stepAndPublish(static_cast<int>(req.ticks));
  return answer(&res, "",
                "stepped " + std::to_string(req.ticks) +
                    " ticks to t = " + std::to_string(world_->time()) + " s");
}

bool SimulatorRos::onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  bool was_paused = false;
  {
    auto lock = lockForCallback();
    if (lockstep_ && !paused_) pause_settled_ = false;
    was_paused = paused_.exchange(true);
  }
  // In lockstep the world stops between two /clock messages: answer once its tick has its
  // /clock (the stepping thread sends it after the usual waits, at most a few timeouts).
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration<double>(3.0 * lockstep_timeout_ + 1.0);
  while (lockstep_ && !pause_settled_ && running_ && ros::ok() &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  auto lock = lockForCallback();
  return answer(&res, "",
                std::string(was_paused ? "already paused" : "paused") +
                    " at t = " + std::to_string(world_->time()) + " s");
}

bool SimulatorRos::onUnpause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  auto lock = lockForCallback();
  const bool was_paused = paused_.exchange(false);
  resync_ = true;
  return answer(&res, "", was_paused ? "running" : "already running");
}

bool SimulatorRos::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  auto lock = lockForCallback();
  world_->reset();
  reset_gate_ = true;  // sim time went back: participants join again with their next ack
  return answer(&res, "", "robots back at their start poses");
}

}  // namespace world
}  // namespace leader_follower
