"""A callback that raises stops its node with the traceback (and then exit status 1)
instead of dying alone in its thread and leaving the node up and frozen."""
import threading

import pytest
import rospy

from leader_follower.nodes import common


@pytest.fixture
def stopping(monkeypatch):
    """rospy's fatal log and shutdown recorded (the lines logged, the shutdown reasons), and
    no failure recorded yet."""
    logged, shutdowns = [], []
    monkeypatch.setattr(rospy, 'logfatal', lambda text, *args: logged.append(text % args))
    monkeypatch.setattr(rospy, 'signal_shutdown', shutdowns.append)
    monkeypatch.setattr(rospy, 'is_shutdown', lambda: bool(shutdowns))
    monkeypatch.setattr(common, '_failures', [])
    return logged, shutdowns


def test_an_exception_in_a_callback_shuts_the_node_down_with_its_traceback(stopping):
    logged, shutdowns = stopping

    def tick(event):
        raise KeyError('no such room')

    def fine(event):
        return event * 2

    assert common.guarded(fine, 'follower')(21) == 42
    assert common.guarded(tick, 'follower')(None) is None
    assert shutdowns == ['follower: a callback raised']
    assert 'follower: tick raised; stopping the node' in logged[0]
    assert "KeyError: 'no such room'" in logged[0] and 'Traceback' in logged[0]
    assert len(common._failures) == 1
    common.guarded(tick, 'follower')(None)  # after shutdown: quiet
    assert len(logged) == 1


def test_the_node_exits_with_status_1_after_a_failed_callback(monkeypatch):
    monkeypatch.setattr(rospy, 'init_node', lambda *args, **kwargs: None)
    monkeypatch.setattr(common, '_failures', ['Traceback ...'])

    class Node:
        def run(self):
            return 0

    assert common.run('follower', Node) == 1
    monkeypatch.setattr(common, '_failures', [])
    assert common.run('follower', Node) == 0


def test_a_node_whose_timer_thread_ended_stops_with_status_1(stopping):
    logged, shutdowns = stopping
    timer = threading.Thread(target=lambda: None)
    timer.start()
    timer.join()
    assert common.spin_watching(timer, 'follower', period=0.01) == 1
    assert logged == ['follower: its timer thread ended; stopping the node']
    assert shutdowns and common._failures


def test_spin_watching_returns_0_at_shutdown_with_its_timer_alive(monkeypatch):
    checks = []
    monkeypatch.setattr(rospy, 'is_shutdown', lambda: len(checks) > 3)
    monkeypatch.setattr(common.time, 'sleep', checks.append)
    stop = threading.Event()
    timer = threading.Thread(target=stop.wait)
    timer.start()
    try:
        assert common.spin_watching(timer, 'follower', period=0.01) == 0
    finally:
        stop.set()
        timer.join()
