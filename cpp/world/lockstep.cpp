#include "leader_follower/world/lockstep.hpp"

#include <algorithm>

namespace leader_follower {
namespace world {

bool LockstepGate::acknowledge(const ParticipantAck& ack) {
  if (ack.leaving) {
    participants_.erase(ack.participant);
    for (const std::string& stream : ack.produced) record(stream, ack.stamp, false);
    return false;
  }
  auto found = participants_.find(ack.participant);
  const bool is_new = found == participants_.end();
  Participant& p = participants_[ack.participant];
  p.node = ack.node;
  std::set<std::string> consumes(ack.consumes.begin(), ack.consumes.end());
  if (!ack.stream.empty()) consumes.insert(ack.stream);
  for (const std::string& stream : consumes) {
    if (p.taken.count(stream)) continue;
    // joining now: what was published before is not waited for
    const auto s = streams_.find(stream);
    p.taken[stream] = s == streams_.end() ? kNotDue : s->second.latest;
  }
  for (auto it = p.taken.begin(); it != p.taken.end();)
    it = consumes.count(it->first) ? std::next(it) : p.taken.erase(it);
  const std::set<std::string> counted(ack.counted.begin(), ack.counted.end());
  for (auto it = p.counted.begin(); it != p.counted.end();)
    it =
        consumes.count(it->first) && counted.count(it->first) ? std::next(it) : p.counted.erase(it);
  for (const std::string& stream : counted)
    if (consumes.count(stream) && !p.counted.count(stream))
      p.counted[stream] = sentOf(stream);  // joining now: what was sent before is taken in
  p.consumes = std::move(consumes);
  if (ack.stream.empty()) {
    p.next_due = ack.next_due;
  } else if (p.counted.count(ack.stream)) {
    ++p.counted[ack.stream];
  } else {
    p.taken[ack.stream] = std::max(p.taken[ack.stream], ack.stamp);
  }
  for (const std::string& stream : ack.produced) record(stream, ack.stamp, false);
  return is_new;
}

void LockstepGate::produced(const std::string& stream, SimNs stamp) { record(stream, stamp, true); }

void LockstepGate::relayed(const std::string& stream, SimNs stamp) {
  Stream& s = streams_[stream];
  if (stamp > s.latest) {
    s.previous = s.latest;
    s.latest = stamp;
  }
}

void LockstepGate::record(const std::string& stream, SimNs stamp, bool source) {
  Stream& s = streams_[stream];
  s.source = s.source || source;
  if (!source) ++s.sent;
  if (stamp > s.latest) {
    s.previous = s.latest;
    s.latest = stamp;
  }
}

SimNs LockstepGate::takenOf(const Participant& p, const std::string& stream) const {
  const auto it = p.taken.find(stream);
  return it == p.taken.end() ? kNotDue : it->second;
}

uint64_t LockstepGate::sentOf(const std::string& stream) const {
  const auto s = streams_.find(stream);
  return s == streams_.end() ? 0 : s->second.sent;
}

bool LockstepGate::holds(const Participant& p, const std::string& stream, SimNs must) const {
  const auto c = p.counted.find(stream);
  if (c != p.counted.end()) return c->second < sentOf(stream);
  return takenOf(p, stream) < must;
}

std::vector<std::string> LockstepGate::publishBlockers() const {
  std::vector<std::string> out;
  for (const auto& [name, p] : participants_) {
    for (const std::string& stream : p.consumes) {
      const auto s = streams_.find(stream);
      if (s == streams_.end()) continue;
      const SimNs must = s->second.source ? s->second.latest : s->second.previous;
      if (holds(p, stream, must)) {
        out.push_back(name);
        break;
      }
    }
  }
  return out;
}

std::vector<std::string> LockstepGate::streamBlockers(SimNs now) const {
  std::vector<std::string> out;
  for (const auto& [name, p] : participants_) {
    for (const std::string& stream : p.consumes) {
      const auto s = streams_.find(stream);
      if (s == streams_.end()) continue;
      const SimNs must = s->second.latest <= now ? s->second.latest : s->second.previous;
      if (holds(p, stream, must)) {
        out.push_back(name);
        break;
      }
    }
  }
  return out;
}

std::vector<std::string> LockstepGate::tickBlockers(SimNs now) const {
  std::vector<std::string> out;
  for (const auto& [name, p] : participants_)
    if (p.next_due != kNotDue && p.next_due <= now) out.push_back(name);
  return out;
}

SimNs LockstepGate::nextDue(SimNs after) const {
  SimNs best = kNotDue;
  for (const auto& entry : participants_) {
    const SimNs due = entry.second.next_due;
    if (due != kNotDue && due > after && (best == kNotDue || due < best)) best = due;
  }
  return best;
}

bool LockstepGate::dueAt(SimNs now) const { return !tickBlockers(now).empty(); }

std::vector<std::string> LockstepGate::keepNodes(const std::set<std::string>& alive) {
  std::vector<std::string> dropped;
  for (auto it = participants_.begin(); it != participants_.end();) {
    if (alive.count(it->second.node)) {
      ++it;
      continue;
    }
    dropped.push_back(it->first);
    it = participants_.erase(it);
  }
  return dropped;
}

bool LockstepGate::remove(const std::string& participant) {
  return participants_.erase(participant) > 0;
}

std::vector<std::string> LockstepGate::names() const {
  std::vector<std::string> out;
  for (const auto& entry : participants_) out.push_back(entry.first);
  return out;
}

std::vector<std::string> LockstepGate::missing(const std::vector<std::string>& expected) const {
  std::vector<std::string> out;
  for (const std::string& name : expected)
    if (!has(name)) out.push_back(name);
  return out;
}

void LockstepGate::noteTimeout(const std::vector<std::string>& holders) {
  ++timeout_count_;
  for (const std::string& name : holders) {
    ++timeouts_[name];
    const auto p = participants_.find(name);
    if (p == participants_.end()) continue;
    for (auto& [stream, taken] : p->second.counted) taken = std::max(taken, sentOf(stream));
  }
}

}  // namespace world
}  // namespace leader_follower
