"""The evaluator node: records ground truth, decides when the run is over, judges it,
writes metrics.json and summary.txt, prints the summary table and exits with a status
that says how it ended (end_condition.EXIT_STATUS). Two wall-clock watchdogs run beside
the sim-time tick: one ends the run with outcome error when a watched node dies or never
starts, the other when sim time stops advancing."""
import json
import math
import os
import threading
import time

import rosgraph
import rospy
from nav_msgs.msg import Odometry
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from leader_follower.evaluation import end_condition
from leader_follower.evaluation.config import ConfigError, load_config
from leader_follower.evaluation.estimate_sampler import EstimateSampler
from leader_follower.evaluation.input_files import input_file_errors
from leader_follower.evaluation.metrics import compute_metrics
from leader_follower.evaluation.node_probe import probe_node
from leader_follower.evaluation.node_watch import NodeWatch
from leader_follower.evaluation.outcome import judge
from leader_follower.evaluation.runlog import RunLog
from leader_follower.evaluation.summary import format_table, summary_rows, write_atomic, \
    write_json
from leader_follower.evaluation.teleport import TeleportCheck
from leader_follower.msg import ContactEvent, FiducialTransformArray, FollowerMode, \
    MissionState
from leader_follower.nodes import lockstep

TICK = 0.1  # s of sim time between two checks of the end condition
WATCH_PERIOD = 1.0  # s of wall time between two rounds of the watchdogs


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class EvaluatorNode:
    def __init__(self, config):
        self.config = config
        self.log = RunLog()
        self.lock = threading.Lock()
        self._finish_lock = threading.Lock()
        self.end = end_condition.EndCondition(config.time_limit, config.settle_time)
        self.exit_status = None
        self._first_tick = None
        self._losses_marked, self._marker_key = [], None
        self.summary_pub = rospy.Publisher('/evaluation/summary', String, queue_size=1,
                                           latch=True)
        self.marker_pub = rospy.Publisher('/evaluation/markers', MarkerArray, queue_size=1,
                                          latch=True)
        self.nodes_pub = rospy.Publisher('/evaluation/nodes', String, queue_size=1, latch=True)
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
        self.teleports = TeleportCheck(config.teleport_distance)
        self.estimates = EstimateSampler({'leader': leader, 'follower': follower})
        self.timer = lockstep.Participant().timer(TICK, self._on_tick)
        self.nodes = NodeWatch(config.watch_nodes, config.startup_timeout,
                               config.respawn_grace)
        self._master = rosgraph.Master(rospy.get_name())
        self._watchdog = threading.Thread(target=self._watch, name='evaluator_watchdog',
                                          daemon=True)
        self._watchdog.start()

    def _watch(self):
        """Wall-clock watchdogs: watched nodes alive, sim time advancing."""
        last_sim, since, published = None, time.monotonic(), None
        while self.exit_status is None and not rospy.is_shutdown():
            time.sleep(WATCH_PERIOD)
            now_wall, now_sim = time.monotonic(), rospy.get_time()
            if now_sim != last_sim:
                last_sim, since = now_sim, now_wall
            elif now_wall - since > self.config.stall_timeout:
                self.finish(end_condition.ERROR, now_sim, [
                    f'sim time stopped at {now_sim:.1f} s for more than '
                    f'{self.config.stall_timeout:g} s of wall time (simulator paused, '
                    'stalled or dead)'])
                return
            with self.lock:
                follower_stopped = self.log.current_mode() == 'stopped'
            for name in self.config.watch_nodes:
                state, address, pid = probe_node(self._master, name)
                may_exit = follower_stopped and name == '/' + self.config.follower
                death = self.nodes.update(now_wall, name, state, address, may_exit, pid)
                if death is not None:
                    self.finish(end_condition.ERROR, now_sim, [death])
                    return
            status = self.nodes.status()
            if status != published:
                self.nodes_pub.publish(String(json.dumps(status)))
                published = status

    @staticmethod
    def _stamp(header):
        stamp = header.stamp.to_sec()
        return stamp if stamp > 0.0 else rospy.get_time()

    def _on_pose(self, msg, robot):
        p, t = msg.pose.pose, self._stamp(msg.header)
        with self.lock:
            self.log.add_pose(robot, t, p.position.x, p.position.y, _yaw(p.orientation))
            jump = self.teleports.update(robot, t, p.position.x, p.position.y)
        if jump is not None and self.exit_status is None:
            self.finish(end_condition.ERROR, t, [jump])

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
            self.estimates.sample(self.log)
            outcome = self.end.check(now, self.log.mission_ended(), self.log.current_mode())
        if self.config.publish_markers:
            self._publish_markers(now)
        if outcome == end_condition.MISSION_OVER and self.nodes.down():
            # A node is down within its grace: judge once it is back, or name its death.
            rospy.logwarn_throttle(5.0, 'evaluator: the mission is over; waiting to judge it '
                                   'until %s is back up or counted dead'
                                   % ', '.join(self.nodes.down()))
            return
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

    def finish(self, outcome, now, errors=()):
        """Judges the run, writes the outputs once; returns the exit status. `outcome` is
        end_condition.MISSION_OVER (judged here), or a final outcome; `errors` say why a
        run ends with outcome error."""
        with self._finish_lock:
            if self.exit_status is not None:
                return self.exit_status
            return self._finish(outcome, now, list(errors))

    def _finish(self, outcome, now, errors):
        with self.lock:
            metrics = compute_metrics(self.log, self.config, now, self.real_time_factor(now))
        failures = []
        if outcome == end_condition.MISSION_OVER:
            outcome, failures = judge(metrics, self.config.final_distance_limit)
        status = end_condition.EXIT_STATUS[outcome]
        metrics = {'outcome': outcome, 'exit_status': status,
                   'failed_criteria': failures, 'errors': errors,
                   'node_restarts': self.nodes.restarts(), **metrics,
                   'parameters': {**vars(self.config),
                                  'target_band': list(self.config.target_band),
                                  'watch_nodes': list(self.config.watch_nodes)}}
        table = format_table(summary_rows(metrics), f'leader_follower run: {outcome}')
        for reason in [f['text'] for f in failures] + errors:
            rospy.logerr(f'evaluator: {outcome}: {reason}')
        folder = os.path.abspath(os.path.expanduser(self.config.output_dir))
        metrics['files'] = {'metrics': os.path.join(folder, 'metrics.json'),
                            'summary': os.path.join(folder, 'summary.txt')}
        try:
            write_json(os.path.join(folder, 'metrics.json'), metrics)
            write_atomic(os.path.join(folder, 'summary.txt'), table + '\n')
        except OSError as error:
            rospy.logerr(f'evaluator: cannot write the metrics to {folder}: {error}')
            status = end_condition.EXIT_STATUS[end_condition.ERROR]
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
        _write_config_error(rospy.get_param('~output_dir', '.'), [str(error)])
        return end_condition.EXIT_STATUS[end_condition.ERROR]
    errors = input_file_errors(config.world_file, config.waypoint_file)
    if errors:  # the one line that names the file, printed as the run's end always is
        path = _write_config_error(config.output_dir, errors)
        print(f'[evaluator] error: {"; ".join(errors)}; metrics in {path}', flush=True)
        return end_condition.EXIT_STATUS[end_condition.ERROR]
    node = EvaluatorNode(config)
    rospy.spin()
    if node.exit_status is None:
        node.timer.shutdown()
        with node.lock:
            last = node.log.last_time()
        return node.finish(end_condition.INTERRUPTED, last if last is not None else 0.0)
    return node.exit_status


def _write_config_error(output_dir, errors):
    """metrics.json of a run that could not start, when output_dir is usable; its path."""
    if not isinstance(output_dir, str):
        return None
    path = os.path.join(os.path.abspath(os.path.expanduser(output_dir)), 'metrics.json')
    try:
        write_json(path, {'outcome': end_condition.ERROR,
                          'exit_status': end_condition.EXIT_STATUS[end_condition.ERROR],
                          'errors': list(errors)})
    except OSError as write_error:
        rospy.logerr(f'evaluator: cannot write {path}: {write_error}')
    return path
