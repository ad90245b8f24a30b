"""A rospy node's part in lockstep simulation (docs/world.md, "Lockstep").

    self.lockstep = lockstep.Participant()
    self.lockstep.subscribe('/follower/scan', LaserScan, self.on_scan)  # acked after each
    self.lockstep.timer(0.1, self.tick)              # instead of rospy.Timer
    self.lockstep.sleep(0.1)                         # instead of rospy.sleep in a loop

The participant joins once the simulator listens on /world/lockstep and every subscription
it consumes has a publisher; nothing is sent before. Without a simulator in lockstep nobody
listens and the calls cost next to nothing, so the node stays a plain ROS node.
"""
import threading
import time

import rospy
import tf2_ros
from rospy.timer import TimerEvent

from leader_follower.msg import LockstepAck

TOPIC = '/world/lockstep'
JOIN_POLL = 0.02  # s of wall time between two checks of the connections
# Timers tick and sleeps wake this far past whole periods of sim time: move_base ticks on
# whole periods, so a goal sent at a tick is in before its tick and its result after it.
PHASE = 0.05


def tf_stream(node):
    """The stream of /tf messages one node publishes (/tf has many publishers)."""
    return '/tf@' + node


def _on_grid(time_ns, period_ns, phase_ns):
    """The first instant at or after time_ns on k * period + phase."""
    return -((phase_ns - time_ns) // period_ns) * period_ns + phase_ns


class Participant:
    """name: the node's name by default. consumes: rospy.Subscriber objects whose messages
    the world waits for (acknowledge each with done), or use subscribe. start=False defers
    joining to the first timer, sleep or start call (a node that must not be waited for
    while it sets up)."""

    def __init__(self, consumes=(), name=None, start=True):
        self.name = name or rospy.get_name()
        self._subscribers = list(consumes)
        self.consumes = [s.resolved_name for s in self._subscribers]
        self._sent = []  # topics published since the last acknowledgement
        self._pub = rospy.Publisher(TOPIC, LockstepAck, queue_size=100, tcp_nodelay=True)
        self._lock = threading.Lock()
        self._next_due = rospy.Time()
        self._joined = False
        self._joining = False
        rospy.on_shutdown(self._leave)
        if start:
            self.start()

    def start(self):
        with self._lock:
            if self._joining:
                return
            self._joining = True
        threading.Thread(target=self._join, name='lockstep_join', daemon=True).start()

    def subscribe(self, topic, data_class, callback, **kwargs):
        """rospy.Subscriber whose messages (with a header) the world waits for: each is
        acknowledged when the callback returns, whichever way."""
        def acknowledged(msg):
            try:
                callback(msg)
            finally:
                self.done(msg.header.stamp, subscriber.resolved_name)
        subscriber = rospy.Subscriber(topic, data_class, acknowledged, **kwargs)
        with self._lock:
            self._subscribers.append(subscriber)
            self.consumes = self.consumes + [subscriber.resolved_name]
        return subscriber

    def produced(self, topic):
        """It published one message on `topic`; the next acknowledgement says so, so the
        world waits for it (a command) or its consumers (stamped like the work acknowledged;
        /tf: tf_stream of this node, for each consumer's TransformListener)."""
        with self._lock:
            self._sent.append(tf_stream(rospy.get_name()) if topic == '/tf' else topic)

    def done(self, stamp, stream=None, produced=()):
        """The message stamped `stamp` of `stream` (default: the only consumed topic) is
        taken in; `produced` names the topics published for it, with the same stamp."""
        if stream is None:
            stream = self.consumes[0] if len(self.consumes) == 1 else ''
        if stream and stream not in self.consumes:
            with self._lock:
                self.consumes = self.consumes + [stream]
        self._send(stamp, stream=stream, produced=list(produced))

    def ticked(self, stamp, next_due):
        """The tick at `stamp` ran; the next one is at `next_due` (None: none pending)."""
        with self._lock:
            self._next_due = next_due if next_due is not None else rospy.Time()
        self._send(stamp)

    def idle(self):
        """Nothing pending: the world no longer waits for this node's ticks."""
        self.ticked(rospy.Time.now(), None)

    def sleep(self, seconds):
        """rospy.sleep that the world waits for: it stops at the wake-up time until the
        node's next sleep, idle or timer call. Wakes at the first k * seconds + PHASE at or
        after now + seconds, so the wake-ups do not depend on when the node started."""
        now = rospy.Time.now()
        step = max(int(round(seconds * 1e9)), 1)
        target = rospy.Time(nsecs=_on_grid(now.to_nsec() + step, step, int(PHASE * 1e9)))
        self.ticked(now, target)
        self.start()
        self._sleep_until(target.to_nsec())

    def timer(self, period, callback):
        """rospy.Timer(rospy.Duration(period), callback) at k * period + PHASE, each tick
        acknowledged after the callback. Returns the timer (shutdown() stops it)."""
        step = int(round(period * 1e9))
        if step <= 0:
            raise ValueError('lockstep timer: period %r must be > 0 s' % period)
        timer = Timer(self, step, callback)
        timer.start()
        return timer

    @staticmethod
    def _sleep_until(target_ns):
        """True once sim time reached target_ns (or went back), False at shutdown. Not
        rospy.sleep: before the first /clock it would count from the first one."""
        cond = rospy.rostime.get_rostime_cond()
        start = rospy.Time.now().to_nsec()
        with cond:
            while not rospy.is_shutdown():
                now = rospy.Time.now().to_nsec()
                if now >= target_ns or now < start:
                    return True
                cond.wait(0.5)
        return False

    def _message(self, stamp):
        msg = LockstepAck(participant=self.name, stamp=stamp, consumes=self.consumes)
        msg.next_due = self._next_due
        return msg

    def _send(self, stamp, stream='', produced=None):
        if not self._joined or self._pub.get_num_connections() == 0:
            return
        with self._lock:
            msg = self._message(stamp)
            msg.produced, self._sent = (produced or []) + self._sent, []
        msg.stream = stream
        self._publish(msg)

    def _publish(self, msg):
        try:
            self._pub.publish(msg)
        except rospy.ROSException:
            pass  # shutting down

    def _join(self):
        while not rospy.is_shutdown():
            if self._pub.get_num_connections() > 0 and \
                    all(s.get_num_connections() > 0 for s in self._subscribers):
                with self._lock:
                    self._joined = True
                    self._sent = []  # sent before the simulator listened: not waited for
                    msg = self._message(rospy.Time.now())
                self._publish(msg)
                return
            time.sleep(JOIN_POLL)

    def _leave(self):
        if self._joined:
            msg = self._message(rospy.Time.now())
            msg.leaving = True
            self._publish(msg)


class Timer(threading.Thread):
    """Participant.timer's thread: ticks on its grid until shutdown() or ROS shutdown."""

    def __init__(self, participant, step, callback):
        super().__init__(name='lockstep_timer', daemon=True)
        self._participant, self._step, self._callback = participant, step, callback
        self._stopped = False

    def shutdown(self):
        self._stopped = True

    def run(self):
        p, step = self._participant, self._step
        phase = int(PHASE * 1e9) % step
        expected = _on_grid(rospy.Time.now().to_nsec() + 1, step, phase)
        p.ticked(rospy.Time.now(), rospy.Time(nsecs=expected))
        p.start()
        last_expected = last_real = None
        try:
            while not self._stopped and p._sleep_until(expected) and not self._stopped:
                real = rospy.Time.now()
                if real.to_nsec() - expected > step or real.to_nsec() < expected:
                    # time jumped: back on the grid
                    expected = _on_grid(real.to_nsec() - step + 1, step, phase)
                current = rospy.Time(nsecs=expected)
                self._callback(TimerEvent(last_expected, last_real, current, real, None))
                last_expected, last_real = current, real
                expected += step
                p.ticked(current, rospy.Time(nsecs=expected))
        finally:
            if not rospy.is_shutdown():
                p.idle()


class TransformListener(tf2_ros.TransformListener):
    """tf2_ros.TransformListener whose /tf messages the world waits for, per publisher
    (tf_stream): a tick at T sees every transform stamped <= T that a participant sent."""

    def __init__(self, buffer, participant, **kwargs):
        self._participant = participant
        super().__init__(buffer, **kwargs)

    def callback(self, data):
        try:
            super().callback(data)
        finally:
            if data.transforms:
                node = data._connection_header.get('callerid', '')
                self._participant.done(max(t.header.stamp for t in data.transforms),
                                       tf_stream(node))
