#pragma once

#include <leader_follower/LockstepAck.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace leader_follower {

// A node's or nodelet's part in lockstep simulation (docs/world.md, "Lockstep"), for the ROS
// edge only. Declare the subscriptions whose messages the world must wait for, then
// acknowledge each message (done, or a Scope that acknowledges when the callback returns)
// and each tick of a timer (ticked). It joins once the simulator listens on /world/lockstep
// and every declared subscription has a publisher; before that nothing is sent. Without a
// simulator in lockstep nobody listens and an acknowledgement costs nothing.
class LockstepParticipant {
 public:
  static constexpr const char* kTopic = "/world/lockstep";

  LockstepParticipant(ros::NodeHandle nh, std::string name,
                      std::vector<ros::Subscriber> consumes = {})
      : name_(std::move(name)), subscriptions_(std::move(consumes)) {
    for (const ros::Subscriber& s : subscriptions_) topics_.push_back(s.getTopic());
    pub_ = nh.advertise<LockstepAck>(kTopic, 100);
    join_timer_ = nh.createWallTimer(ros::WallDuration(0.02),
                                     [this](const ros::WallTimerEvent&) { tryJoin(); });
  }
  ~LockstepParticipant() {
    if (!joined_) return;
    LockstepAck msg = base(ros::Time::now());
    msg.leaving = true;
    pub_.publish(msg);
  }
  LockstepParticipant(const LockstepParticipant&) = delete;
  LockstepParticipant& operator=(const LockstepParticipant&) = delete;

  // The message stamped `stamp` of `topic` (default: the only declared one) is taken in;
  // `produced` names the topics published for it, with the same stamp.
  void done(const ros::Time& stamp, const std::vector<std::string>& produced = {},
            const std::string& topic = "") {
    if (!joined_ || pub_.getNumSubscribers() == 0) return;
    LockstepAck msg = base(stamp);
    if (topic.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      msg.stream = topics_.empty() ? "" : topics_.front();
    } else {
      msg.stream = topic;
    }
    msg.produced.insert(msg.produced.begin(), produced.begin(), produced.end());
    pub_.publish(msg);
  }

  // Messages without a stamp (a Twist) on `topic` are taken in: the world counts the
  // acknowledgements (took) against the messages their producers said they sent. Needs no
  // publisher to join.
  void consumeCounted(const std::string& topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::find(topics_.begin(), topics_.end(), topic) == topics_.end()) topics_.push_back(topic);
    if (std::find(counted_.begin(), counted_.end(), topic) == counted_.end())
      counted_.push_back(topic);
  }

  // One message of the counted `topic` is taken in, and what it made this node send (sent)
  // is out.
  void took(const std::string& topic) {
    consumeCounted(topic);
    if (!joined_ || pub_.getNumSubscribers() == 0) return;
    LockstepAck msg = base(ros::Time::now());
    msg.stream = topic;
    pub_.publish(msg);
  }

  // Calls took(topic) when the callback leaves the scope, whichever way it returns.
  class TookScope {
   public:
    TookScope(LockstepParticipant* participant, std::string topic)
        : participant_(participant), topic_(std::move(topic)) {}
    ~TookScope() {
      if (participant_) participant_->took(topic_);
    }
    TookScope(const TookScope&) = delete;
    TookScope& operator=(const TookScope&) = delete;

   private:
    LockstepParticipant* participant_;
    std::string topic_;
  };

  // A simulator in lockstep listens: what this node publishes is waited for.
  bool active() const { return joined_ && pub_.getNumSubscribers() > 0; }

  // One message went out on `topic` (a command the world must take in before it steps on);
  // the next acknowledgement says so.
  void sent(const std::string& topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    sent_.push_back(topic);
  }

  // The tick at `stamp` ran; the next one is at `next_due`.
  void ticked(const ros::Time& stamp, const ros::Time& next_due) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      next_due_ = next_due;
    }
    if (!joined_ || pub_.getNumSubscribers() == 0) return;
    pub_.publish(base(stamp));
  }

  // Acknowledges the message when the callback leaves the scope, whichever way it returns.
  class Scope {
   public:
    Scope(LockstepParticipant* participant, const ros::Time& stamp)
        : participant_(participant), stamp_(stamp) {}
    ~Scope() {
      if (participant_) participant_->done(stamp_, produced_);
    }
    void produced(const std::string& topic) { produced_.push_back(topic); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    LockstepParticipant* participant_;
    ros::Time stamp_;
    std::vector<std::string> produced_;
  };

  // Acknowledges the tick at `stamp` (next one at `next_due`) when the callback returns.
  class TickScope {
   public:
    TickScope(LockstepParticipant* participant, const ros::Time& stamp, const ros::Time& next_due)
        : participant_(participant), stamp_(stamp), next_due_(next_due) {}
    ~TickScope() {
      if (participant_) participant_->ticked(stamp_, next_due_);
    }
    TickScope(const TickScope&) = delete;
    TickScope& operator=(const TickScope&) = delete;

   private:
    LockstepParticipant* participant_;
    ros::Time stamp_, next_due_;
  };

 private:
  LockstepAck base(const ros::Time& stamp) {
    LockstepAck msg;
    msg.participant = name_;
    msg.stamp = stamp;
    std::lock_guard<std::mutex> lock(mutex_);
    msg.consumes = topics_;
    msg.counted = counted_;
    msg.next_due = next_due_;
    msg.produced.swap(sent_);
    return msg;
  }

  void tryJoin() {
    if (joined_ || pub_.getNumSubscribers() == 0) return;
    for (const ros::Subscriber& s : subscriptions_)
      if (s.getNumPublishers() == 0) return;
    joined_ = true;
    join_timer_.stop();
    LockstepAck hello = base(ros::Time::now());
    hello.produced.clear();  // sent before the simulator listened: not waited for
    pub_.publish(hello);
  }

  std::string name_;
  std::vector<ros::Subscriber> subscriptions_;
  std::vector<std::string> topics_;   // the subscriptions' topics, then counted ones (mutex_)
  std::vector<std::string> counted_;  // of topics_, those without stamps (mutex_)
  ros::Publisher pub_;
  ros::WallTimer join_timer_;
  std::atomic<bool> joined_{false};
  std::mutex mutex_;
  ros::Time next_due_;  // zero: no tick pending
  std::vector<std::string> sent_;
};

}  // namespace leader_follower
