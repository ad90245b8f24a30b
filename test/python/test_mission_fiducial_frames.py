import math
import os
import subprocess

import pytest

from leader_follower.fiducial_frames import Detection, FiducialFrames

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SEEN = Detection(0, (0.1, 0.0, 1.2), (0.0, 0.0, 0.0, 2.0))


def test_frames_carry_the_image_stamp_and_course_name():
    frames, problems = FiducialFrames().frames('follower_tf/camera_rgb_optical_frame', 12.5,
                                               [SEEN, Detection(7, (0, 0, 1), (0, 0, 0, 1))])
    assert problems == []
    assert [(f.child, f.stamp) for f in frames] == [
        ('fiducial_marker', 12.5), ('fiducial_0', 12.5), ('fiducial_7', 12.5)]
    assert frames[0].parent == 'follower_tf/camera_rgb_optical_frame'
    assert frames[0].rotation == pytest.approx((0, 0, 0, 1))


def test_only_the_configured_id_is_the_marker_and_empty_frame_uses_default():
    frames, _ = FiducialFrames(marker_id=7, per_id_frames=False).frames(
        '', 1.0, [SEEN, Detection(7, (0, 0, 1), (0, 0, 0, 1))])
    assert [(f.parent, f.child, f.translation) for f in frames] == [
        ('follower_tf/camera_rgb_optical_frame', 'fiducial_marker', (0.0, 0.0, 1.0))]
    frames, _ = FiducialFrames(marker_id=-1, per_id_frames=False).frames('cam', 1.0, [SEEN])
    assert frames[0].child == 'fiducial_marker'


def test_repeated_or_older_stamps_are_not_published_again_until_reset():
    frames = FiducialFrames(per_id_frames=False)
    assert frames.frames('cam', 2.0, [SEEN])[0]
    assert frames.frames('cam', 2.0, [SEEN])[0] == []
    assert frames.frames('cam', 1.0, [SEEN])[0] == []
    frames.reset()
    assert frames.frames('cam', 1.0, [SEEN])[0]


@pytest.mark.parametrize('bad, kind, message', [
    (Detection(0, (math.nan, 0, 1), (0, 0, 0, 1)), 'translation',
     'fiducial 0 ignored: translation (nan, 0.0, 1.0) is not finite'),
    (Detection(0, (0, 0, math.inf), (0, 0, 0, 1)), 'translation', 'is not finite'),
    (Detection(0, (0, 0, 1), (0, 0, 0, 0)), 'rotation', 'zero length'),
    (Detection(0, (0, 0, 1), (0, 0, math.nan, 1)), 'rotation', 'is not finite'),
    (Detection(3, (1e30, 0, 1), (0, 0, 0, 1)), 'distance',
     'fiducial 3 ignored: translation (1e+30, 0.0, 1.0) is 1e+30 m from the camera, more than '
     '~max_distance 20 m'),
])
def test_bad_detections_are_reported_not_published(bad, kind, message):
    frames, problems = FiducialFrames().frames('cam', 1.0, [bad, SEEN])
    assert len(problems) == 1 and problems[0].kind == kind and message in problems[0].text
    assert [f.child for f in frames] == ['fiducial_marker', 'fiducial_0']


def test_huge_quaternion_components_are_normalised_without_overflow():
    frames, problems = FiducialFrames(per_id_frames=False).frames(
        'cam', 1.0, [Detection(0, (0, 0, 1), (0, 0, 1e300, 1e300))])
    assert problems == []
    assert frames[0].rotation == pytest.approx((0, 0, math.sqrt(0.5), math.sqrt(0.5)))


def test_teleop_without_a_terminal_exits_with_a_message_not_a_traceback():
    script = os.path.join(ROOT, 'python', 'scripts', 'teleop_key')
    result = subprocess.run(['/usr/bin/python3', script], stdin=subprocess.DEVNULL,
                            capture_output=True, text=True, timeout=30)
    assert result.returncode == 1
    assert 'needs a terminal' in result.stderr and 'Traceback' not in result.stderr
