"""Key-to-velocity mapping in the style of turtlebot3_teleop_key (no terminal, no rospy)."""
from dataclasses import dataclass

from leader_follower._core import waffle

HELP = """Drive the robot (turtlebot3_teleop_key keys):
        w
   a    s    d
        x
w/x : increase/decrease linear velocity (Waffle: up to {max_linear:.2f} m/s)
a/d : increase/decrease angular velocity (Waffle: up to {max_angular:.2f} rad/s)
space or s : stop
CTRL-C or q : quit
Record a room meanwhile with: rosservice call room_service "<room>"
"""

QUIT_KEYS = ('\x03', 'q')


@dataclass
class TeleopKeys:
    max_linear: float = waffle.max_linear_speed     # m/s
    max_angular: float = waffle.max_angular_speed   # rad/s
    linear_step: float = 0.01    # m/s per key press
    angular_step: float = 0.1    # rad/s per key press
    linear: float = 0.0
    angular: float = 0.0

    def __post_init__(self):
        for name in ('max_linear', 'max_angular', 'linear_step', 'angular_step'):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0:
                raise ValueError('teleop_key: ~%s = %r must be a positive number' % (name, value))

    def help(self):
        return HELP.format(max_linear=self.max_linear, max_angular=self.max_angular)

    def press(self, key):
        """Apply one key; returns True when the velocity changed, False otherwise."""
        before = (self.linear, self.angular)
        if key == 'w':
            self.linear = self._clamp(self.linear + self.linear_step, self.max_linear)
        elif key == 'x':
            self.linear = self._clamp(self.linear - self.linear_step, self.max_linear)
        elif key == 'a':
            self.angular = self._clamp(self.angular + self.angular_step, self.max_angular)
        elif key == 'd':
            self.angular = self._clamp(self.angular - self.angular_step, self.max_angular)
        elif key in (' ', 's'):
            self.linear = self.angular = 0.0
        return (self.linear, self.angular) != before

    @staticmethod
    def _clamp(value, limit):
        return round(max(-limit, min(limit, value)), 6)

    def status(self):
        return 'currently: linear %.2f m/s, angular %.2f rad/s' % (self.linear, self.angular)
