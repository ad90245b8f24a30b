"""The evaluator node: records ground truth, decides when the run is over, writes
metrics.json and summary.txt, prints the summary table and exits with a status that
says why it ended (end_condition.EXIT_STATUS)."""
import json
import math
import os
import threading
import time

import rospy
from nav_msgs.msg import Odometry
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from leader_follower.evaluation import end_condition
from leader_follower.evaluation.config import ConfigError, load_config
from leader_follower.evaluation.metrics import compute_metrics
from leader_follower.evaluation.runlog import RunLog
from leader_follower.evaluation.summary import format_table, summary_rows, write_atomic, \
    write_json
from leader_follower.msg import ContactEvent, FiducialTransformArray, FollowerMode, \
    MissionState
from leader_follower.nodes import lockstep

TICK = 0.1  # s of sim time between two checks of the end condition


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class EvaluatorNode:
    def __init__(self, config):
        self.config = config
        self.log = RunLog()
        self.lock = threading.Lock()
        self.end = end_condition.EndCondition(config.time_limit, config.settle_time)
        self.exit_status = None
        self._first_tick = None
        self._losses_marked, self._marker_key = [], None
        self.summary_pub = rospy.Publisher('/evaluation/summary', String, queue_size=1,
                                           latch=True)
        self.marker_pub = rospy.Publisher('/evaluation/markers', MarkerArray, queue_size=1,
                                          latch=True)
        leader, follower = config.leader, config.follower
        self._subs = [
            rospy.Subscriber(f'/{leader}/ground_truth', Odometry, self._on_pose,
                             'leader', queue_size=200),
            rospy.Subscriber(f'/{follower}/ground_truth', Odometry, self._on_pose,
                             'follower', queue_size=200),
            rospy.Subscriber('/world/contacts', ContactEvent, self._on_contact, queue_size=50),
            rospy.Subscriber(f'/{follower}/mode', FollowerMode, self._on_mode, queue_size=20),
            rospy.Subscriber(f'/{leader}/mission_state', MissionState, self._on_mission,
                             queue_size=20),
            rospy.Subscriber('/fiducial_transforms', FiducialTransformArray,
                             self._on_fiducials, queue_size=50),
        ]
        self.timer = lockstep.Participant().timer(TICK, self._on_tick)

    @staticmethod
    def _stamp(header):
        stamp = header.stamp.to_sec()
        return stamp if stamp > 0.0 else rospy.get_time()

    def _on_pose(self, msg, robot):
        p = msg.pose.pose
        with self.lock:
            self.log.add_pose(robot, self._stamp(msg.header), p.position.x, p.position.y,
                              _yaw(p.orientation))

    def _on_contact(self, msg):
        with self.lock:
            self.log.add_contact(self._stamp(msg.header), msg.body_a, msg.body_b,
                                 msg.point.x, msg.point.y)

    def _on_mode(self, msg):
        with self.lock:
            self.log.add_mode(self._stamp(msg.header), msg.mode, msg.reason)

    def _on_mission(self, msg):
        g = msg.goal.position
        with self.lock:
            self.log.add_mission(self._stamp(msg.header), msg.room, msg.room_index,
                                 msg.room_count, msg.ended, g.x, g.y)

    def _on_fiducials(self, msg):
        if any(f.fiducial_id == self.config.fiducial_id for f in msg.transforms):
            with self.lock:
                self.log.add_detection(self._stamp(msg.header))

    def _on_tick(self, event):
        now = rospy.get_time()
        if now <= 0.0 or self.exit_status is not None:
            return
        if self._first_tick is None:
            self._first_tick = (now, time.monotonic())
        with self.lock:
            outcome = self.end.check(now, self.log.mission_ended(), self.log.current_mode())
        if self.config.publish_markers:
            self._publish_markers(now)
        if outcome is not None:
            self.finish(outcome, now)

    def _publish_markers(self, now):
        from leader_follower.evaluation.rviz_markers import build_markers
        with self.lock:
            log = self.log
            last = log.detections[-1] if log.detections else None
            if (last is not None and now - last > self.config.loss_timeout and log.follower
                    and (not self._losses_marked or self._losses_marked[-1][0] != last)):
                self._losses_marked.append((last, log.follower[-1].x, log.follower[-1].y))
            rooms = [(u.room, u.x, u.y) for u in log.mission if not u.ended]
            goal = None if not log.mission or log.mission[-1].ended else rooms[-1][1:]
            hits = [(c.x, c.y) for c in log.contacts]
        key = (len(rooms), goal, len(self._losses_marked), len(hits))
        if key != self._marker_key:
            self._marker_key = key
            losses = [(x, y) for _, x, y in self._losses_marked]
            self.marker_pub.publish(build_markers(rospy.Time.from_sec(now), rooms, goal,
                                                  losses, hits))

    def real_time_factor(self, now):
        if self._first_tick is None:
            return None
        sim, wall = now - self._first_tick[0], time.monotonic() - self._first_tick[1]
        return sim / wall if wall > 0.0 and sim > 0.0 else None

    def finish(self, outcome, now):
        """Writes the outputs once; returns the exit status."""
        if self.exit_status is not None:
            return self.exit_status
        with self.lock:
            metrics = compute_metrics(self.log, self.config, now, self.real_time_factor(now))
        status = end_condition.EXIT_STATUS[outcome]
        metrics = {'outcome': outcome, 'exit_status': status, **metrics,
                   'parameters': {**vars(self.config),
                                  'target_band': list(self.config.target_band)}}
        table = format_table(summary_rows(metrics), f'leader_follower run: {outcome}')
        folder = os.path.abspath(os.path.expanduser(self.config.output_dir))
        metrics['files'] = {'metrics': os.path.join(folder, 'metrics.json'),
                            'summary': os.path.join(folder, 'summary.txt')}
        try:
            write_json(os.path.join(folder, 'metrics.json'), metrics)
            write_atomic(os.path.join(folder, 'summary.txt'), table + '\n')
        except OSError as error:
            rospy.logerr(f'evaluator: cannot write the metrics to {folder}: {error}')
            status = end_condition.EXIT_STATUS['write_error']
        print(table, flush=True)
        print(f'[evaluator] {outcome}: metrics in {os.path.join(folder, "metrics.json")}',
              flush=True)
        if not rospy.is_shutdown():
            self.summary_pub.publish(String(json.dumps(metrics)))
        self.exit_status = status
        if self.config.exit_when_done and not rospy.is_shutdown():
            rospy.signal_shutdown(f'run over: {outcome}')
        return status


def main(argv=None):
    rospy.init_node('evaluator', argv=argv)
    try:
        config = load_config(rospy.get_param('~', {}), source=rospy.get_name())
    except ConfigError as error:
        rospy.logfatal(str(error))
        return end_condition.EXIT_STATUS['config_error']
    node = EvaluatorNode(config)
    rospy.spin()
    if node.exit_status is None:
        node.timer.shutdown()
        with node.lock:
            last = node.log.last_time()
        return node.finish(end_condition.INTERRUPTED, last if last is not None else 0.0)
    return node.exit_status
