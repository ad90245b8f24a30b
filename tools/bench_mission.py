"""Cost of the mission's per-tick logic: FollowerMachine.step and leader_from_marker.

Run: /usr/bin/python3 tools/bench_mission.py (with the workspace's setup.bash sourced).
Prints microseconds per call, the machine and the command.
"""
import math
import os
import platform
import random
import sys
import timeit

from leader_follower.following.machine import FollowerMachine
from leader_follower.following.types import NAV_ACTIVE, FollowerParams, Inputs
from leader_follower.goal_geometry import Pose2D, leader_from_marker
from leader_follower.leader_goal import parse_leader_goal
from leader_follower.marker_layout import course_layout
from leader_follower.machine_info import cpu_model
from leader_follower.transforms import compose, quaternion_from_yaw

CALLS = 20000


def main():
    rng = random.Random(0)
    layout = course_layout()
    plates = [compose(((rng.uniform(-5, 5), rng.uniform(-5, 5), 0),
                       quaternion_from_yaw(rng.uniform(-3, 3))), layout.back.transform)
              for _ in range(100)]
    goal = parse_leader_goal(['kitchen', [3.0, -3.5, 0, 0, 0, 0, 1]])
    machine = FollowerMachine(FollowerParams(), 0.0)
    ticks = iter(range(10 ** 9))

    def follow_tick():
        t = next(ticks) * 0.1
        leader = Pose2D(2.0 + 0.1 * math.sin(t), 0.5 * math.cos(t), 0.0)
        machine.step(Inputs(t, Pose2D(0, 0, 0), leader, t - 0.05, goal, False, NAV_ACTIVE))

    def estimate():
        translation, rotation = plates[next(ticks) % len(plates)]
        leader_from_marker(translation, rotation, layout, previous_yaw=0.3)

    print('bench_mission: %s, %d cores, Python %s' % (cpu_model(), os.cpu_count(),
                                                      platform.python_version()))
    print('command: %s %s' % (sys.executable, ' '.join(sys.argv)))
    for name, function in (('FollowerMachine.step (detect_follow)', follow_tick),
                           ('leader_from_marker', estimate)):
        seconds = min(timeit.repeat(function, number=CALLS, repeat=3))
        print('%-38s %7.1f us per call' % (name, seconds / CALLS * 1e6))


if __name__ == '__main__':
    main()
