"""The time series of one run, as plain Python values (sim time in seconds)."""
import collections

Pose = collections.namedtuple('Pose', 't x y yaw')
ModeChange = collections.namedtuple('ModeChange', 't mode reason')
MissionUpdate = collections.namedtuple('MissionUpdate', 't room index count ended x y')
Contact = collections.namedtuple('Contact', 't body_a body_b x y')

MODES = ('detect_follow', 'rotate_search', 'explore', 'stopped')


class RunLog:
    """What the evaluator keeps of a run; filled by the node or from a bag."""

    def __init__(self):
        self.leader = []
        self.follower = []
        self.modes = []
        self.mission = []
        self.detections = []
        self.contacts = []
        # What each robot's localization believed (map -> base_footprint on tf), by robot.
        self.estimates = {'leader': [], 'follower': []}

    def add_pose(self, robot, t, x, y, yaw):
        track = self.leader if robot == 'leader' else self.follower
        if track and t < track[-1].t:
            track.clear()  # the simulation was reset: keep the new run only
        track.append(Pose(t, x, y, yaw))

    def add_estimate(self, robot, t, x, y, yaw):
        track = self.estimates[robot]
        if track and t <= track[-1].t:
            if t < track[-1].t:
                track.clear()  # the simulation was reset
            else:
                return  # the same tf sample again
        track.append(Pose(t, x, y, yaw))

    def add_mode(self, t, mode, reason=''):
        if self.modes and self.modes[-1].mode == mode:
            return
        self.modes.append(ModeChange(t, mode, reason))

    def add_mission(self, t, room, index, count, ended, x, y):
        update = MissionUpdate(t, room, index, count, ended, x, y)
        if self.mission and self.mission[-1][1:] == update[1:]:
            return  # a latched repeat
        self.mission.append(update)

    def add_detection(self, t):
        self.detections.append(t)

    def add_contact(self, t, body_a, body_b, x, y):
        self.contacts.append(Contact(t, body_a, body_b, x, y))

    def current_mode(self):
        return self.modes[-1].mode if self.modes else None

    def mission_ended(self):
        return bool(self.mission) and self.mission[-1].ended

    def start_time(self):
        """The start of the evaluated window: the first mission update, else the first pose."""
        if self.mission:
            return self.mission[0].t
        firsts = [track[0].t for track in (self.leader, self.follower) if track]
        return min(firsts) if firsts else None

    def last_time(self):
        times = [track[-1].t for track in (self.leader, self.follower) if track]
        times += [series[-1].t for series in (self.modes, self.mission, self.contacts) if series]
        if self.detections:
            times.append(self.detections[-1])
        return max(times) if times else None
