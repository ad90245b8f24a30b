"""Jumps of a robot's ground truth that no drive can make: /world/reset (robots back at
their start poses) or /world/set_robot_pose during a run. Plain logic over the evaluator's
ground-truth samples (sim time, map frame)."""
import math

SPEED_BOUND = 1.0  # m/s, well above what a TurtleBot3 drives (0.26 m/s)


class TeleportCheck:
    def __init__(self, jump):
        self.jump = jump
        self._last = {}

    def update(self, robot, t, x, y):
        """Takes one sample; returns a text naming the jump when the robot moved more than
        `jump` + SPEED_BOUND * dt since its previous sample, None otherwise."""
        last = self._last.get(robot)
        self._last[robot] = (t, x, y)
        if last is None or t < last[0]:
            return None
        moved = math.hypot(x - last[1], y - last[2])
        if moved <= self.jump + SPEED_BOUND * (t - last[0]):
            return None
        return (f'the {robot} jumped {moved:.2f} m in {t - last[0]:.2f} s at {t:.1f} s of sim '
                f'time, from ({last[1]:.2f}, {last[2]:.2f}) to ({x:.2f}, {y:.2f}) (a /world/reset '
                'or /world/set_robot_pose during the run): the run is not comparable')
