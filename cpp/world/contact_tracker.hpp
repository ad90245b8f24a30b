#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// Box2D user data of a body: 0 for the walls, robot index + 1 for a robot.
constexpr uintptr_t kWallBodyId = 0;

// Turns Box2D fixture contacts into one event per body pair: a pair touching through several
// fixtures counts once, and a pair must stay apart for `debounce_ticks` before touching again
// counts as a new contact (so a robot pressed against a wall is one contact, not a stream).
class ContactTracker : public b2ContactListener {
 public:
  ContactTracker(std::vector<std::string> robot_names, uint64_t debounce_ticks,
                 const uint64_t* tick)
      : names_(std::move(robot_names)), debounce_ticks_(debounce_ticks), tick_(tick) {}

  void BeginContact(b2Contact* contact) override;
  void EndContact(b2Contact* contact) override;

  std::vector<ContactEvent> take();
  uint64_t count() const { return count_; }
  void resetCount() { count_ = 0; }

 private:
  struct PairState {
    int touching = 0;
    bool ever_apart = false;
    uint64_t apart_since = 0;
  };
  using Pair = std::pair<uintptr_t, uintptr_t>;
  static Pair pairOf(b2Contact* contact);
  std::string bodyName(uintptr_t id) const;

  std::vector<std::string> names_;
  uint64_t debounce_ticks_;
  const uint64_t* tick_;
  std::map<Pair, PairState> pairs_;
  std::vector<ContactEvent> pending_;
  uint64_t count_ = 0;
};

}  // namespace world
}  // namespace leader_follower
