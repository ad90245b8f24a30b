import math
import random

import numpy as np
import pytest

from leader_follower import goal_geometry as geo
from leader_follower._core import waffle
from leader_follower.following import clearance
from leader_follower.marker_layout import course_layout
from leader_follower.transforms import (compose, inverse, normalize_angle, quaternion_from_euler,
                                        quaternion_from_matrix, quaternion_from_yaw,
                                        rotation_matrix)

LAYOUT = course_layout()


def leader_transform(x, y, yaw):
    return (x, y, 0.0), quaternion_from_yaw(yaw)


def test_quaternion_from_euler_matches_tf():
    transformations = pytest.importorskip('tf.transformations')
    rng = random.Random(1)
    for _ in range(50):
        r, p, y = (rng.uniform(-3, 3) for _ in range(3))
        np.testing.assert_allclose(quaternion_from_euler(r, p, y),
                                   transformations.quaternion_from_euler(r, p, y), atol=1e-12)


def test_matrix_round_trip_and_inverse():
    rng = random.Random(2)
    for _ in range(50):
        q = quaternion_from_euler(*(rng.uniform(-3, 3) for _ in range(3)))
        back = quaternion_from_matrix(rotation_matrix(q))
        assert abs(abs(np.dot(back, q)) - 1) < 1e-9
        t = ((rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1)), q)
        identity = compose(t, inverse(t))
        np.testing.assert_allclose(identity[0], (0, 0, 0), atol=1e-9)
        assert abs(identity[1][3]) == pytest.approx(1, abs=1e-9)


@pytest.mark.parametrize('face_yaw', [0.0, math.pi])
def test_face_rotation_is_the_documented_plate_frame(face_yaw):
    face = LAYOUT.front if face_yaw == 0 else LAYOUT.back
    c, s = math.cos(face_yaw), math.sin(face_yaw)
    rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    expected = rz @ np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_allclose(rotation_matrix(face.rotation), expected, atol=1e-12)
    z_axis = rotation_matrix(face.rotation)[:, 2]
    np.testing.assert_allclose(z_axis, (c, s, 0), atol=1e-12)


def test_course_layout_values():
    assert [f.name for f in LAYOUT.faces] == ['leader_marker_front', 'leader_marker_back',
                                              'leader_marker_left', 'leader_marker_right']
    assert LAYOUT.front.translation == (0.061, 0.0, 0.30)
    assert LAYOUT.back.translation == (-0.189, 0.0, 0.30)
    assert [f.yaw for f in LAYOUT.faces] == [0.0, math.pi, math.pi / 2, -math.pi / 2]
    two = course_layout(front_x=-0.04, back_x=-0.05, sides=False)
    assert [f.name for f in two.faces] == ['leader_marker_front', 'leader_marker_back']
    assert LAYOUT.parent_frame == 'leader_tf/base_footprint'
    assert (LAYOUT.dictionary, LAYOUT.marker_id, LAYOUT.size) == (0, 0, 0.15)
    assert LAYOUT.border == pytest.approx(0.05)
    with pytest.raises(ValueError, match='at least one module'):
        course_layout(border_modules=0)


def test_plates_make_a_box_inside_the_footprint():
    # each plate (with its border) spans 0.25 m; edges meet at the box's corners, so no
    # plate hides part of another's face, and the box stays inside the Waffle's outline
    half = LAYOUT.size / 2 + LAYOUT.border
    corners = set()
    for face in LAYOUT.faces:
        c, s = math.cos(face.yaw), math.sin(face.yaw)
        for side in (-half, half):
            corners.add((round(face.x - s * side, 6), round(face.y + c * side, 6)))
    assert len(corners) == 4
    for x, y in corners:
        assert -0.205 <= x <= 0.077 and abs(y) <= 0.145


@pytest.mark.parametrize('layout', [LAYOUT, course_layout(front_x=-0.04, back_x=-0.05,
                                                          sides=False)])
def test_leader_recovered_from_every_face_for_many_poses(layout):
    # the heading guess may be off by less than half the angle between two faces
    spread = 0.7 if len(layout.faces) == 4 else 1.2
    rng = random.Random(3)
    for _ in range(200):
        x, y, yaw = rng.uniform(-8, 8), rng.uniform(-5, 5), rng.uniform(-math.pi, math.pi)
        for face in layout.faces:
            plate = compose(leader_transform(x, y, yaw), face.transform)
            guess = yaw + rng.uniform(-spread, spread)
            leader, seen = geo.leader_from_marker(plate[0], plate[1], layout, previous_yaw=guess)
            assert seen is face
            assert leader.x == pytest.approx(x, abs=1e-9)
            assert leader.y == pytest.approx(y, abs=1e-9)
            assert normalize_angle(leader.yaw - yaw) == pytest.approx(0, abs=1e-9)


def test_without_history_the_back_face_is_assumed():
    plate = compose(leader_transform(1.0, 2.0, 0.5), LAYOUT.back.transform)
    leader, face = geo.leader_from_marker(plate[0], plate[1], LAYOUT)
    assert face is LAYOUT.back
    assert leader.yaw == pytest.approx(0.5)


def test_tilted_marker_still_gives_the_heading():
    # tilted about the plate's horizontal x axis and turned in its own plane (about z)
    tilt = compose(((0, 0, 0), quaternion_from_euler(0.3, 0, 0)),
                   ((0, 0, 0), quaternion_from_euler(0, 0, 0.2)))
    plate = compose(compose(leader_transform(0, 0, 1.0), LAYOUT.back.transform), tilt)
    leader, _ = geo.leader_from_marker(plate[0], plate[1], LAYOUT)
    assert leader.yaw == pytest.approx(1.0, abs=1e-9)


def test_follow_goal_on_line_of_sight_for_many_poses():
    rng = random.Random(4)
    for _ in range(500):
        leader = geo.Pose2D(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 3))
        follower = geo.Pose2D(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 3))
        d = rng.uniform(0.3, 1.5)
        goal = geo.follow_goal(follower, leader, d)
        assert geo.distance(goal, leader) == pytest.approx(d, abs=1e-9)
        cross = (leader.x - follower.x) * (goal.y - follower.y) - \
            (leader.y - follower.y) * (goal.x - follower.x)
        assert cross == pytest.approx(0, abs=1e-9)
        gap = geo.distance(follower, leader)
        # on the follower's side of the leader: the goal is nearer the follower than the leader is
        assert geo.distance(goal, follower) == pytest.approx(abs(gap - d), abs=1e-9)
        assert goal.yaw == leader.yaw
        facing = geo.follow_goal(follower, leader, d, heading='line_of_sight')
        bearing = math.atan2(leader.y - facing.y, leader.x - facing.x)
        assert normalize_angle(facing.yaw - bearing) == pytest.approx(0, abs=1e-9)


def test_course_margin_formula_is_wrong_off_the_diagonal():
    leader, follower, d = geo.Pose2D(3, 0, 0), geo.Pose2D(0, 0, 0), 0.8
    course = geo.Pose2D(leader.x - d, leader.y - d, 0)
    assert geo.distance(course, leader) == pytest.approx(d * math.sqrt(2))
    goal = geo.follow_goal(follower, leader, d)
    assert (goal.x, goal.y) == pytest.approx((2.2, 0.0))


def test_follow_goal_degenerate_and_bad_mode():
    p = geo.Pose2D(1, 1, 0)
    assert geo.follow_goal(p, p, 0.8) is None
    with pytest.raises(ValueError, match='heading'):
        geo.follow_goal(p, geo.Pose2D(2, 2, 0), 0.8, heading='north')


def test_bearing_in_view_and_pose_from_transform():
    f = geo.Pose2D(0, 0, 0)
    assert geo.bearing_in_view(f, geo.Pose2D(2, 1, 0), 0.67)
    assert not geo.bearing_in_view(f, geo.Pose2D(-2, 0, 0), 0.67)
    pose = geo.pose2d_from_transform((1, 2, 0), quaternion_from_yaw(2.0))
    assert pose == pytest.approx((1, 2, 2.0))


def test_scan_clearance_for_turning_and_backing():
    ranges = [math.inf] * 360
    ranges[0] = 1.0      # 1 m straight ahead of the scanner
    ranges[180] = 0.40   # behind the scanner
    ranges[90] = 0.30    # to the left
    points = clearance.scan_points(ranges, 0.0, 2 * math.pi / 360, 0.12, 3.5,
                                   origin=(*waffle.laser_in_base[:2], 0.0))
    laser_x = waffle.laser_in_base[0]
    assert len(points) == 3
    assert clearance.turn_clearance(points) == pytest.approx(math.hypot(laser_x, 0.30), abs=1e-6)
    # The return 0.40 m behind the scanner, from the footprint's rear edge.
    assert clearance.rear_clearance(points) == pytest.approx(
        0.40 - laser_x + waffle.rear_x, abs=1e-6)
    front_edge = max(x for x, _ in waffle.footprint)
    assert clearance.front_clearance(points) == pytest.approx(1.0 + laser_x - front_edge,
                                                              abs=1e-6)
    assert clearance.circumscribed_radius() == pytest.approx(0.2511, abs=1e-4)
    empty = clearance.scan_points([0.05, math.nan], 0.0, 0.1, 0.12, 3.5)
    assert clearance.turn_clearance(empty) == math.inf
    assert clearance.rear_clearance(empty) == math.inf
    assert clearance.front_clearance(empty) == math.inf
    assert clearance.nearest_x(points) == pytest.approx(laser_x, abs=1e-6)  # the left return
    assert clearance.nearest_x(empty) is None


def test_turn_room_is_the_turn_the_swept_footprint_leaves_free_on_each_side():
    # a return 0.2 m to the left of the centre, beside the robot's short front half: the
    # front swings past it turning left (inside 0.165 m of the centre); turning right the rear
    # corner (0.251 m) comes round to it
    beside_front = np.array([[0.05, 0.20]])
    left = clearance.turn_room(beside_front, 1.0)
    right = clearance.turn_room(beside_front, -1.0)
    assert left == pytest.approx(math.pi)
    assert 0.3 < right < 1.2     # until the rear corner comes round
    # the old rule refuses both: the return is nearer than min_turn_clearance (0.28 m)
    assert clearance.turn_clearance(beside_front) < 0.28
    # a return inside the grown footprint leaves no turn at all; none leaves the limit
    touching = np.array([[0.0, 0.16]])
    assert clearance.turn_room(touching, 1.0) == 0.0
    assert clearance.turn_room(touching, -1.0) == 0.0
    assert clearance.turn_room(np.empty((0, 2)), 1.0, limit=1.0) == 1.0
    # beyond the circumscribed radius nothing is hit
    assert clearance.turn_room(np.array([[0.0, 0.3]]), -1.0) == pytest.approx(math.pi)


def test_turn_room_matches_a_brute_force_sweep_of_the_footprint():
    rng = np.random.default_rng(3)
    footprint = clearance.WAFFLE_FOOTPRINT
    xs, ys = [p[0] for p in footprint], [p[1] for p in footprint]
    for _ in range(40):
        point = rng.uniform(-0.3, 0.3, size=(1, 2))
        for direction in (1.0, -1.0):
            room = clearance.turn_room(point, direction, margin=0.0, step=0.01)
            swept = 0.0
            for angle in np.arange(0.0, math.pi + 0.005, 0.01):
                a = direction * angle
                # the point in the turned robot's frame
                x = math.cos(a) * point[0, 0] + math.sin(a) * point[0, 1]
                y = -math.sin(a) * point[0, 0] + math.cos(a) * point[0, 1]
                if min(xs) < x < max(xs) and min(ys) < y < max(ys):
                    break
                swept = angle
            else:
                swept = math.pi
            assert room == pytest.approx(swept, abs=0.011)
