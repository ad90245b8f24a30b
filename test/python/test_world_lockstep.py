"""The lockstep gate (pybind11) driving a model of the mission's pipeline: a world that
steps at 100 Hz and publishes its state at 50 Hz, a camera that renders at 30 Hz into a
detector, both with a queue of one, and a follower ticking at 10 Hz, each taking a random
number of wall steps per message. Whatever the delays: no message is dropped and every
tick sees every detection up to its time."""
import random

import pytest

from leader_follower import _world

MS = 1000000
STATE, IMAGE = '/world/state', '/follower/camera/rgb/image_raw'


class Node:
    """A consumer with a queue of one (a newer message replaces the waiting one)."""

    def __init__(self, rng, slowest):
        self.rng, self.slowest = rng, slowest
        self.waiting, self.job, self.left, self.dropped = None, None, 0, 0

    def receive(self, msg):
        if self.waiting is not None:
            self.dropped += 1
        self.waiting = msg

    def work(self):
        """One wall step; returns the message finished in it, if any."""
        if self.job is None and self.waiting is not None:
            self.job, self.waiting = self.waiting, None
            self.left = self.rng.randint(0, self.slowest)
        if self.job is None:
            return None
        if self.left > 0:
            self.left -= 1
            return None
        done, self.job = self.job, None
        return done


def run(seed, ticks=600):
    rng = random.Random(seed)
    gate = _world.LockstepGate()
    camera, detector = Node(rng, 4), Node(rng, 6)
    gate.acknowledge('camera', 0, consumes=[STATE])
    gate.acknowledge('detector', 0, consumes=[IMAGE])
    gate.acknowledge('follower', 0, next_due=100 * MS)
    next_frame, detected, ticks_seen, steps = 0, [], [], 0

    def serve():
        nonlocal next_frame, steps
        steps += 1
        state = camera.work()
        if state is not None:
            produced = []
            if state >= next_frame:  # the frame clock: 30 Hz from the 50 Hz states
                next_frame += 33333333
                detector.receive(state)
                produced = [IMAGE]
            gate.acknowledge('camera', state, stream=STATE, consumes=[STATE], produced=produced)
        image = detector.work()
        if image is not None:
            detected.append(image)
            gate.acknowledge('detector', image, stream=IMAGE, consumes=[IMAGE])
        assert steps < 100000, 'the gate never opened'

    for tick in range(1, ticks + 1):
        now = tick * 10 * MS
        if tick % 2 == 0:
            while gate.publish_blockers():
                serve()
            camera.receive(now)
            gate.produced(STATE, now)
        if tick % 2 == 0 or gate.tick_blockers(now):
            while gate.stream_blockers(now):
                serve()
            for _ in gate.tick_blockers(now):  # the follower's tick at `now`
                ticks_seen.append((now, max(detected, default=None)))
                gate.acknowledge('follower', now, next_due=now + 100 * MS)
        serve()  # the nodes go on working while the world steps
    return camera, detector, detected, ticks_seen


@pytest.mark.parametrize('seed', [0, 1, 2, 3])
def test_no_frame_dropped_and_ticks_see_every_detection(seed):
    camera, detector, detected, ticks_seen = run(seed)
    assert camera.dropped == 0 and detector.dropped == 0
    frames = [t for t in range(20 * MS, 6000 * MS + 1, 20 * MS)]
    expected, next_frame = [], 0
    for t in frames:
        if t >= next_frame:
            expected.append(t)
            next_frame += 33333333
    assert detected == expected[:len(detected)]
    assert len(detected) >= len(expected) - 1  # the last may still be in work at the end
    assert [t for t, _ in ticks_seen] == [k * 100 * MS for k in range(1, 61)]
    for now, latest in ticks_seen:
        assert latest == max(t for t in expected if t <= now)


def test_departed_nodes_are_dropped_and_leaving_ones_removed():
    gate = _world.LockstepGate()
    gate.acknowledge('/follower/camera', 0, consumes=[STATE], node='/follower/vision_manager')
    gate.acknowledge('/leader', 0, next_due=50 * MS)
    assert gate.tick_blockers(50 * MS) == ['/leader']
    assert gate.next_due(0) == 50 * MS
    assert gate.keep_nodes({'/follower/vision_manager'}) == ['/leader']
    assert gate.missing(['/leader', '/follower/camera']) == ['/leader']
    gate.acknowledge('/follower/camera', 0, leaving=True)
    assert gate.names() == []
