#include "contact_tracker.hpp"

#include <algorithm>

namespace leader_follower {
namespace world {

ContactTracker::Pair ContactTracker::pairOf(b2Contact* contact) {
  const uintptr_t a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
  const uintptr_t b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
  return {std::min(a, b), std::max(a, b)};
}

std::string ContactTracker::bodyName(uintptr_t id) const {
  return id == kWallBodyId ? "wall" : names_[id - 1];
}

void ContactTracker::BeginContact(b2Contact* contact) {
  const Pair pair = pairOf(contact);
  PairState& state = pairs_[pair];
  const bool new_contact =
      state.touching == 0 && (!state.ever_apart || *tick_ - state.apart_since > debounce_ticks_);
  ++state.touching;
  if (!new_contact) return;
  b2WorldManifold manifold;
  contact->GetWorldManifold(&manifold);
  b2Vec2 point = manifold.points[0];
  if (contact->GetManifold()->pointCount == 0) {
    point = 0.5f * (contact->GetFixtureA()->GetBody()->GetPosition() +
                    contact->GetFixtureB()->GetBody()->GetPosition());
  }
  pending_.push_back({*tick_, bodyName(pair.first), bodyName(pair.second), point.x, point.y});
  ++count_;
}

void ContactTracker::EndContact(b2Contact* contact) {
  PairState& state = pairs_[pairOf(contact)];
  if (state.touching > 0 && --state.touching == 0) {
    state.ever_apart = true;
    state.apart_since = *tick_;
  }
}

std::vector<ContactEvent> ContactTracker::take() {
  std::vector<ContactEvent> out;
  out.swap(pending_);
  return out;
}

}  // namespace world
}  // namespace leader_follower
