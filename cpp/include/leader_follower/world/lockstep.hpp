#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace leader_follower {
namespace world {

// Sim time in nanoseconds (ros::Time::toNSec), so that stamps compare exactly.
using SimNs = int64_t;
constexpr SimNs kNotDue = -1;

// One acknowledgement of a lockstep participant: "my work for `stamp` is done".
struct ParticipantAck {
  std::string participant;   // unique name (the node's or nodelet's name)
  std::string node;          // the ROS node that sent it; its departure drops the participant
  SimNs stamp = 0;           // the sim time of the message or tick it finished
  std::string stream;        // the stream whose message it took in; empty for a tick
  SimNs next_due = kNotDue;  // when it runs next (a timer or sleep); kNotDue: nothing pending
  std::vector<std::string> consumes;  // every stream it takes part on (each ack repeats them)
  std::vector<std::string> produced;  // streams it published on, stamped `stamp`
  bool leaving = false;               // the participant stops taking part
  // Of `consumes`, the streams without stamps (a geometry_msgs/Twist the participant relays):
  // each acknowledgement of one counts one message taken in, against the messages its
  // producers said they sent.
  std::vector<std::string> counted;
};

// The wait set of lockstep simulation, without ROS. Participants declare the streams they
// consume and, when periodic, the sim time they next run; the simulator asks, before each
// publication and before letting the clock pass a time, who still holds it back.
//
// Rules: a message on a stream the simulator produces must be taken in by every consumer
// before the simulator publishes its next sensor data; a message on a stream a participant
// produced (an image, a detection) may still be in work then, the one before it may not
// (consumers with a queue of one drop nothing); before the clock is published at T every
// message stamped <= T is taken in, and after it every participant due at or before T must
// have acknowledged that tick. A stream without stamps (acknowledged `counted`) holds its
// consumer in both waits until it took in as many messages as its producers said they sent.
class LockstepGate {
 public:
  // Registers the participant (new: returns true) or records its progress. A new
  // participant is not waited for on messages produced before it joined. A leaving one is
  // removed (returns false).
  bool acknowledge(const ParticipantAck& ack);
  // The simulator published on `stream` (a source stream) at `stamp`.
  void produced(const std::string& stream, SimNs stamp);
  // The simulator published on `stream` at `stamp`, to be taken in before the clock passes
  // `stamp` only (as a participant's stream: its consumers may still work on the latest
  // message when the next sensor data go out).
  void relayed(const std::string& stream, SimNs stamp);

  // Participants that hold back the simulator's next sensor publication.
  std::vector<std::string> publishBlockers() const;
  // Participants that hold back /clock = `now`: every message stamped <= now taken in.
  std::vector<std::string> streamBlockers(SimNs now) const;
  // Participants due at or before `now` that have not acknowledged that tick.
  std::vector<std::string> tickBlockers(SimNs now) const;
  // The earliest sim time a participant is due after `after`, or kNotDue.
  SimNs nextDue(SimNs after) const;
  bool dueAt(SimNs now) const;

  // Drops every participant whose node is not in `alive`; returns the names dropped.
  std::vector<std::string> keepNodes(const std::set<std::string>& alive);
  bool remove(const std::string& participant);
  bool has(const std::string& participant) const { return participants_.count(participant) > 0; }
  size_t size() const { return participants_.size(); }
  std::vector<std::string> names() const;
  // Of `expected`, the names that have not registered yet.
  std::vector<std::string> missing(const std::vector<std::string>& expected) const;

  // Waits that ran out of wall time: counted per participant that was still holding (whose
  // counted streams are then taken as caught up, so that a lost message holds only once).
  void noteTimeout(const std::vector<std::string>& holders);
  const std::map<std::string, int>& timeouts() const { return timeouts_; }
  int timeoutCount() const { return timeout_count_; }

 private:
  struct Stream {
    SimNs latest = kNotDue, previous = kNotDue;
    bool source = false;  // produced by the simulator
    uint64_t sent = 0;    // messages its producers said they sent
  };
  struct Participant {
    std::string node;
    std::set<std::string> consumes;
    std::map<std::string, SimNs> taken;  // per consumed stream: the latest stamp taken in
    SimNs next_due = kNotDue;
    std::map<std::string, uint64_t> counted;  // per counted stream: messages taken in
  };

  void record(const std::string& stream, SimNs stamp, bool source);
  SimNs takenOf(const Participant& p, const std::string& stream) const;
  // The participant holds on a stream: `must` is the stamp it must have taken in.
  bool holds(const Participant& p, const std::string& stream, SimNs must) const;
  uint64_t sentOf(const std::string& stream) const;

  std::map<std::string, Participant> participants_;
  std::map<std::string, Stream> streams_;
  std::map<std::string, int> timeouts_;
  int timeout_count_ = 0;
};

}  // namespace world
}  // namespace leader_follower
