"""The evaluator's check for robots moved by /world/reset or /world/set_robot_pose."""
from leader_follower.evaluation.teleport import TeleportCheck


def test_driving_is_no_jump():
    check = TeleportCheck(0.5)
    for i in range(100):
        assert check.update('leader', 0.1 * i, 0.026 * i, 0.0) is None


def test_a_jump_is_named_with_robot_time_and_places():
    check = TeleportCheck(0.5)
    assert check.update('leader', 10.0, 4.0, 3.0) is None
    assert check.update('follower', 10.05, 1.0, 1.0) is None  # robots are apart
    text = check.update('leader', 10.1, 2.0, 3.0)
    assert text.startswith('the leader jumped 2.00 m in 0.10 s at 10.1 s of sim time, '
                           'from (4.00, 3.00) to (2.00, 3.00)')
    assert '/world/reset' in text


def test_a_long_gap_allows_a_long_move():
    check = TeleportCheck(0.5)
    check.update('leader', 0.0, 0.0, 0.0)
    assert check.update('leader', 5.0, 5.0, 0.0) is None  # 1 m/s over 5 s, plus 0.5 m
    assert check.update('leader', 5.1, 5.7, 0.0) is not None


def test_time_going_back_starts_over():
    check = TeleportCheck(0.5)
    check.update('leader', 10.0, 4.0, 3.0)
    assert check.update('leader', 2.0, 0.0, 0.0) is None
