"""The leader's filtered pose and velocity from marker detections (an alpha-beta filter).

Each detection is compared with the prediction at its image stamp: one further away than
gate + max_speed * dt is an outlier and rejected (a bad corner fit, the wrong face); after
reset_after outliers in a row the measurements win and the filter restarts on them. Between
detections the pose is extrapolated along the velocity for at most predict_limit seconds.
"""
import math

from leader_follower.goal_geometry import Pose2D


class LeaderTracker:
    def __init__(self, gate=0.5, max_speed=0.35, position_gain=0.4, velocity_gain=0.1,
                 predict_limit=1.5, reset_after=3):
        self.gate, self.max_speed = gate, max_speed
        self.position_gain, self.velocity_gain = position_gain, velocity_gain
        self.predict_limit, self.reset_after = predict_limit, reset_after
        self.pose = None          # Pose2D at self.stamp
        self.velocity = (0.0, 0.0)
        self.stamp = None         # image stamp of the latest accepted detection, s
        self.rejected = 0         # outliers in a row

    def _reset(self, pose, stamp):
        self.pose, self.velocity, self.stamp, self.rejected = pose, (0.0, 0.0), stamp, 0

    def _extrapolate(self, dt):
        dt = min(max(dt, 0.0), self.predict_limit)
        vx, vy = self.velocity
        return self.pose.x + vx * dt, self.pose.y + vy * dt

    def update(self, pose, stamp):
        """Feed one detection (leader Pose2D at image time stamp); True when accepted."""
        if self.stamp is None or stamp - self.stamp > self.predict_limit:
            self._reset(pose, stamp)
            return True
        dt = stamp - self.stamp
        if dt <= 0:
            return False
        px, py = self._extrapolate(dt)
        ex, ey = pose.x - px, pose.y - py
        if math.hypot(ex, ey) > self.gate + self.max_speed * dt:
            self.rejected += 1
            if self.rejected >= self.reset_after:
                self._reset(pose, stamp)
                return True
            return False
        vx = self.velocity[0] + self.velocity_gain * ex / dt
        vy = self.velocity[1] + self.velocity_gain * ey / dt
        speed = math.hypot(vx, vy)
        if speed > self.max_speed:
            vx, vy = vx * self.max_speed / speed, vy * self.max_speed / speed
        self.pose = Pose2D(px + self.position_gain * ex, py + self.position_gain * ey, pose.yaw)
        self.velocity, self.stamp, self.rejected = (vx, vy), stamp, 0
        return True

    def age(self, now):
        """Seconds since the latest accepted detection's image, None before the first."""
        return None if self.stamp is None else now - self.stamp

    def estimate(self, now):
        """The leader's pose predicted at now (at most predict_limit ahead), None before
        the first detection."""
        if self.pose is None:
            return None
        x, y = self._extrapolate(now - self.stamp)
        return Pose2D(x, y, self.pose.yaw)

    def speed(self):
        return math.hypot(*self.velocity)

    def heading(self, moving=0.05):
        """Where the leader was going: its velocity's direction when it moves faster than
        `moving` m/s, else its own yaw (None before the first detection)."""
        if self.pose is None:
            return None
        if self.speed() > moving:
            return math.atan2(self.velocity[1], self.velocity[0])
        return self.pose.yaw
