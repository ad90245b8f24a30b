"""Which tf frames the fiducial broadcaster publishes for one FiducialTransformArray.

Each frame carries the image's stamp (the course used now(), which made an old detection
look new). Plain data in, plain data out: FrameOut(parent, child, stamp, translation,
rotation), so a unit test needs no rospy. A detection that cannot be a marker seen by the
camera (a translation not finite or farther than max_distance, a zero or non-finite
quaternion) is dropped and reported as a Problem(kind, text).
"""
import math
from collections import namedtuple

from leader_follower.transforms import normalize_quaternion

FrameOut = namedtuple('FrameOut', 'parent child stamp translation rotation')
Detection = namedtuple('Detection', 'fiducial_id translation rotation')
Problem = namedtuple('Problem', 'kind text')


class _Dropped(ValueError):
    def __init__(self, kind, text):
        super().__init__(text)
        self.kind = kind


class FiducialFrames:
    def __init__(self, marker_id=0, child_frame='fiducial_marker', per_id_frames=True,
                 default_parent='follower_tf/camera_rgb_optical_frame', max_distance=20.0):
        self.marker_id = marker_id          # -1: the first detection of any id
        self.max_distance = max_distance    # m from the camera; farther is not a detection
        self.child_frame = child_frame
        self.per_id_frames = per_id_frames
        self.default_parent = default_parent
        self._last_stamp = {}

    def frames(self, parent, stamp, detections):
        """(frames to publish, problems to report) for one message; stamp in seconds."""
        parent = parent or self.default_parent
        out, problems, named = [], [], False
        for d in detections:
            try:
                translation, rotation = self._checked(d)
            except _Dropped as error:
                problems.append(Problem(error.kind, 'fiducial %d ignored: %s'
                                        % (d.fiducial_id, error)))
                continue
            children = ['fiducial_%d' % d.fiducial_id] if self.per_id_frames else []
            if not named and self.marker_id in (-1, d.fiducial_id):
                children.insert(0, self.child_frame)
                named = True
            for child in children:
                if self._last_stamp.get(child, -math.inf) >= stamp:
                    continue  # tf2 refuses a repeated or older stamp for the same frame
                self._last_stamp[child] = stamp
                out.append(FrameOut(parent, child, stamp, translation, rotation))
        return out, problems

    def reset(self):
        """Forget stamps, e.g. after sim time jumped back (/world/reset)."""
        self._last_stamp.clear()

    def _checked(self, d):
        translation = tuple(float(v) for v in d.translation)
        if not all(math.isfinite(v) for v in translation):
            raise _Dropped('translation', 'translation %s is not finite' % (translation,))
        distance = math.sqrt(sum(v * v for v in translation))
        if distance > self.max_distance:
            raise _Dropped('distance', 'translation %s is %.3g m from the camera, more than '
                           '~max_distance %.3g m' % (translation, distance, self.max_distance))
        try:
            return translation, normalize_quaternion(d.rotation)
        except ValueError as error:
            raise _Dropped('rotation', str(error)) from None
