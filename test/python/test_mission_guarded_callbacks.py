"""A callback that raises stops its node with the traceback (and then exit status 1)
instead of dying alone in its thread and leaving the node up and frozen."""
import rospy

from leader_follower.nodes import common


def test_an_exception_in_a_callback_shuts_the_node_down_with_its_traceback(monkeypatch):
    logged, shutdowns = [], []
    monkeypatch.setattr(rospy, 'logfatal', lambda text, *args: logged.append(text % args))
    monkeypatch.setattr(rospy, 'signal_shutdown', shutdowns.append)
    monkeypatch.setattr(rospy, 'is_shutdown', lambda: bool(shutdowns))
    monkeypatch.setattr(common, '_failures', [])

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
