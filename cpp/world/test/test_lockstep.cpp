#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "leader_follower/world/lockstep.hpp"

namespace lfw = leader_follower::world;
using Names = std::vector<std::string>;

namespace {

constexpr lfw::SimNs kMs = 1000000;

lfw::ParticipantAck ack(const std::string& name, lfw::SimNs stamp, const std::string& stream,
                        const Names& consumes, const Names& produced = {}) {
  lfw::ParticipantAck a;
  a.participant = name;
  a.node = "/" + name;
  a.stamp = stamp;
  a.stream = stream;
  a.consumes = consumes;
  a.produced = produced;
  return a;
}

lfw::ParticipantAck tick(const std::string& name, lfw::SimNs stamp, lfw::SimNs next_due) {
  lfw::ParticipantAck a = ack(name, stamp, "", {});
  a.next_due = next_due;
  return a;
}

}  // namespace

TEST(Lockstep, NothingHoldsWithoutParticipants) {
  lfw::LockstepGate gate;
  gate.produced("/scan", 10 * kMs);
  EXPECT_TRUE(gate.publishBlockers().empty());
  EXPECT_TRUE(gate.streamBlockers(10 * kMs).empty());
  EXPECT_TRUE(gate.tickBlockers(10 * kMs).empty());
  EXPECT_EQ(gate.nextDue(0), lfw::kNotDue);
}

TEST(Lockstep, SourceMessageHoldsUntilTakenIn) {
  lfw::LockstepGate gate;
  EXPECT_TRUE(gate.acknowledge(ack("nav", 0, "", {"/scan"})));
  EXPECT_FALSE(gate.acknowledge(ack("nav", 0, "", {"/scan"})));
  gate.produced("/scan", 200 * kMs);
  EXPECT_EQ(gate.publishBlockers(), Names{"nav"});
  EXPECT_EQ(gate.streamBlockers(200 * kMs), Names{"nav"});
  gate.acknowledge(ack("nav", 100 * kMs, "/scan", {"/scan"}));  // an older one: still held
  EXPECT_EQ(gate.publishBlockers(), Names{"nav"});
  gate.acknowledge(ack("nav", 200 * kMs, "/scan", {"/scan"}));
  EXPECT_TRUE(gate.publishBlockers().empty());
  EXPECT_TRUE(gate.streamBlockers(200 * kMs).empty());
}

TEST(Lockstep, LateJoinerIsNotWaitedForOnEarlierMessages) {
  lfw::LockstepGate gate;
  gate.produced("/state", 20 * kMs);
  gate.acknowledge(ack("camera", 0, "", {"/state"}));
  EXPECT_TRUE(gate.publishBlockers().empty());
  gate.produced("/state", 40 * kMs);
  EXPECT_EQ(gate.publishBlockers(), Names{"camera"});
}

TEST(Lockstep, AcknowledgementBeforeTheProducerSaysSoIsKept) {
  lfw::LockstepGate gate;
  gate.acknowledge(ack("detector", 0, "", {"/image"}));
  gate.acknowledge(ack("detector", 30 * kMs, "/image", {"/image"}));
  gate.acknowledge(ack("camera", 30 * kMs, "/state", {"/state"}, {"/image"}));
  EXPECT_TRUE(gate.streamBlockers(30 * kMs).empty());
}

TEST(Lockstep, DerivedStreamMayLagByItsLatestMessage) {
  lfw::LockstepGate gate;
  gate.acknowledge(ack("camera", 0, "", {"/state"}));
  gate.acknowledge(ack("detector", 0, "", {"/image"}));
  gate.produced("/state", 20 * kMs);
  EXPECT_EQ(gate.publishBlockers(), Names{"camera"});
  gate.acknowledge(ack("camera", 20 * kMs, "/state", {"/state"}, {"/image"}));
  // the image of 20 ms may still be in detection when the state of 40 ms goes out ...
  EXPECT_TRUE(gate.publishBlockers().empty());
  // ... but not when the clock reaches 20 ms
  EXPECT_EQ(gate.streamBlockers(20 * kMs), Names{"detector"});
  gate.produced("/state", 40 * kMs);
  gate.acknowledge(ack("camera", 40 * kMs, "/state", {"/state"}, {"/image"}));
  // two images out, the first not taken in: the next state would let it drop
  EXPECT_EQ(gate.publishBlockers(), Names{"detector"});
  gate.acknowledge(ack("detector", 20 * kMs, "/image", {"/image"}));
  EXPECT_TRUE(gate.publishBlockers().empty());
  EXPECT_EQ(gate.streamBlockers(40 * kMs), Names{"detector"});
  gate.acknowledge(ack("detector", 40 * kMs, "/image", {"/image"}));
  EXPECT_TRUE(gate.streamBlockers(40 * kMs).empty());
}

TEST(Lockstep, TickHoldsFromItsDueTime) {
  lfw::LockstepGate gate;
  gate.acknowledge(tick("follower", 0, 100 * kMs));
  gate.acknowledge(tick("leader", 0, 150 * kMs));
  EXPECT_EQ(gate.nextDue(0), 100 * kMs);
  EXPECT_EQ(gate.nextDue(100 * kMs), 150 * kMs);
  EXPECT_TRUE(gate.tickBlockers(90 * kMs).empty());
  EXPECT_FALSE(gate.dueAt(90 * kMs));
  EXPECT_EQ(gate.tickBlockers(100 * kMs), Names{"follower"});
  gate.acknowledge(tick("follower", 100 * kMs, 200 * kMs));
  EXPECT_TRUE(gate.tickBlockers(100 * kMs).empty());
  EXPECT_EQ(gate.tickBlockers(150 * kMs), Names{"leader"});
  gate.acknowledge(tick("leader", 150 * kMs, lfw::kNotDue));  // idle: nothing pending
  EXPECT_EQ(gate.tickBlockers(10000 * kMs), Names{"follower"});
  EXPECT_EQ(gate.nextDue(0), 200 * kMs);
}

TEST(Lockstep, StreamAcknowledgementKeepsTheTickSchedule) {
  lfw::LockstepGate gate;
  gate.acknowledge(tick("follower", 0, 100 * kMs));
  gate.acknowledge(ack("follower", 50 * kMs, "/scan", {"/scan"}));
  EXPECT_EQ(gate.tickBlockers(100 * kMs), Names{"follower"});
}

TEST(Lockstep, DroppingStreamsAndParticipants) {
  lfw::LockstepGate gate;
  gate.acknowledge(ack("nav", 0, "", {"/scan", "/odom"}));
  gate.acknowledge(ack("camera", 0, "", {"/state"}));
  gate.produced("/odom", 20 * kMs);
  EXPECT_EQ(gate.publishBlockers(), Names{"nav"});
  gate.acknowledge(ack("nav", 0, "", {"/scan"}));  // no longer consumes /odom
  EXPECT_TRUE(gate.publishBlockers().empty());

  lfw::ParticipantAck leaving = ack("nav", 0, "", {});
  leaving.leaving = true;
  EXPECT_FALSE(gate.acknowledge(leaving));
  EXPECT_FALSE(gate.has("nav"));
  EXPECT_EQ(gate.missing({"nav", "camera"}), Names{"nav"});

  gate.acknowledge(ack("detector", 0, "", {"/image"}));
  EXPECT_EQ(gate.keepNodes({"/detector"}), Names{"camera"});
  EXPECT_EQ(gate.names(), Names{"detector"});
  EXPECT_TRUE(gate.remove("detector"));
  EXPECT_EQ(gate.size(), 0u);
}

TEST(Lockstep, TimeoutsAreCounted) {
  lfw::LockstepGate gate;
  gate.noteTimeout({"a", "b"});
  gate.noteTimeout({"a"});
  EXPECT_EQ(gate.timeoutCount(), 2);
  EXPECT_EQ(gate.timeouts().at("a"), 2);
  EXPECT_EQ(gate.timeouts().at("b"), 1);
}

TEST(Lockstep, CountedStreamHoldsUntilEveryMessageIsRelayed) {
  lfw::LockstepGate gate;
  lfw::ParticipantAck joining = ack("nav", 0, "", {"/scan", "/request"});
  joining.counted = {"/request"};
  gate.acknowledge(joining);
  gate.acknowledge(tick("follower", 0, 50 * kMs));
  EXPECT_TRUE(gate.streamBlockers(50 * kMs).empty());
  // the follower's tick sent a request; nav's acknowledgement carries its own clock's stamp
  gate.acknowledge(ack("follower", 50 * kMs, "", {}, {"/request"}));
  EXPECT_EQ(gate.streamBlockers(50 * kMs), Names{"nav"});
  EXPECT_EQ(gate.publishBlockers(), Names{"nav"});
  lfw::ParticipantAck relayed = ack("nav", 40 * kMs, "/request", {"/scan", "/request"});
  relayed.counted = {"/request"};
  gate.acknowledge(relayed);
  EXPECT_TRUE(gate.streamBlockers(50 * kMs).empty());
  // relayed before the producer's acknowledgement arrives: no hold either way
  gate.acknowledge(relayed);
  EXPECT_TRUE(gate.streamBlockers(150 * kMs).empty());
  gate.acknowledge(ack("follower", 150 * kMs, "", {}, {"/request"}));
  EXPECT_TRUE(gate.streamBlockers(150 * kMs).empty());
  // a lost message holds until a timeout, once
  gate.acknowledge(ack("follower", 250 * kMs, "", {}, {"/request"}));
  EXPECT_EQ(gate.streamBlockers(250 * kMs), Names{"nav"});
  gate.noteTimeout({"nav"});
  EXPECT_TRUE(gate.streamBlockers(250 * kMs).empty());
}

TEST(Lockstep, CountedStreamJoinerIsNotWaitedForOnEarlierMessages) {
  lfw::LockstepGate gate;
  gate.acknowledge(ack("follower", 50 * kMs, "", {}, {"/request"}));
  lfw::ParticipantAck joining = ack("nav", 60 * kMs, "", {"/request"});
  joining.counted = {"/request"};
  gate.acknowledge(joining);
  EXPECT_TRUE(gate.streamBlockers(60 * kMs).empty());
}

TEST(Lockstep, RelayedStreamHoldsOnlyTheClock) {
  lfw::LockstepGate gate;
  gate.acknowledge(ack("follower", 0, "/tf@/world", {"/tf@/world"}));
  gate.relayed("/tf@/world", 20 * kMs);
  EXPECT_TRUE(gate.publishBlockers().empty());
  EXPECT_TRUE(gate.streamBlockers(10 * kMs).empty());
  EXPECT_EQ(gate.streamBlockers(20 * kMs), Names{"follower"});
  gate.acknowledge(ack("follower", 20 * kMs, "/tf@/world", {"/tf@/world"}));
  EXPECT_TRUE(gate.streamBlockers(20 * kMs).empty());
}
