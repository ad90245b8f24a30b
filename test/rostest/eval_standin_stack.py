#!/usr/bin/python3
"""Stand-in for the simulator and mission nodes: replays the synthetic run on the real
topics, owning /clock, at ~real_time_factor times wall time."""
import time

import rospy
from rosgraph_msgs.msg import Clock

from leader_follower.evaluation import synthetic
from leader_follower.evaluation.synthetic_msgs import clock, to_messages

LATCHED = ('/leader/mission_state', '/follower/mode')


def main():
    rospy.init_node('standin_stack')
    rate = rospy.get_param('~real_time_factor', 10.0)
    end = rospy.get_param('~end_time', synthetic.END_TIME)
    stream = synthetic.events(end=end, contacts=rospy.get_param('~contacts', True))
    clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
    types = {}
    for event in stream:
        for topic, msg in to_messages(event):
            types.setdefault(topic, type(msg))
    pubs = {topic: rospy.Publisher(topic, kind, queue_size=1000, latch=topic in LATCHED)
            for topic, kind in types.items()}
    deadline = time.monotonic() + 20.0
    while any(p.get_num_connections() == 0 for p in pubs.values()):
        if time.monotonic() > deadline or rospy.is_shutdown():
            rospy.logerr('standin_stack: the evaluator did not subscribe within 20 s')
            return
        time.sleep(0.05)
    wall_start, sim_now = time.monotonic(), -1.0
    for seq, event in enumerate(stream):
        if rospy.is_shutdown():
            return
        if event[0] > sim_now:
            sim_now = event[0]
            lag = wall_start + sim_now / rate - time.monotonic()
            if lag > 0:
                time.sleep(lag)
            clock_pub.publish(clock(sim_now))
        for topic, msg in to_messages(event, seq):
            pubs[topic].publish(msg)
    while not rospy.is_shutdown():
        sim_now += 0.1
        clock_pub.publish(clock(sim_now))
        time.sleep(0.1 / rate)


if __name__ == '__main__':
    main()
