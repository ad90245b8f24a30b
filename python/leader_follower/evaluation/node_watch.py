"""Which of the mission's nodes died: plain logic over probes made by the evaluator.

A probe says a node is 'up' (registered and answering), 'down' (not registered, or its
address refuses connections) or 'busy' (it did not answer in time: not taken as down). A
node that is down for longer than `respawn_grace` after it was up has died; one that comes
back within it (roslaunch respawned it) has restarted. A node never up within
`startup_timeout` of the first probe never started. Times are wall seconds: this is about
processes, not the simulation.
"""
import dataclasses

UP, DOWN, BUSY = 'up', 'down', 'busy'


@dataclasses.dataclass
class _Node:
    seen: bool = False
    address: str = None
    down_since: float = None
    restarts: int = 0


class NodeWatch:
    def __init__(self, names, startup_timeout, respawn_grace):
        self.names = list(names)
        self.startup_timeout = startup_timeout
        self.respawn_grace = respawn_grace
        self._nodes = {name: _Node() for name in self.names}
        self._start = None

    def update(self, now, name, state, address=None, may_exit=False):
        """Takes one probe of `name`; returns a text when the node has died or never
        started, None otherwise. `may_exit`: the node has finished its job, and its exit
        is not a death."""
        if self._start is None:
            self._start = now
        node = self._nodes[name]
        if state == BUSY:
            return None
        if state == UP:
            if node.down_since is not None or (node.seen and address != node.address):
                node.restarts += 1
            node.seen, node.address, node.down_since = True, address, None
            return None
        if not node.seen:
            if now - self._start > self.startup_timeout:
                return f'node {name} never started (not up within {self.startup_timeout:g} s)'
            return None
        if may_exit:
            node.down_since = None
            return None
        if node.down_since is None:
            node.down_since = now
        if now - node.down_since > self.respawn_grace:
            return f'node {name} died (down for more than {self.respawn_grace:g} s)'
        return None

    def down(self):
        """Names of the nodes that are down now, within their grace (not yet dead, maybe
        coming back)."""
        return [name for name, node in self._nodes.items() if node.down_since is not None]

    def restarts(self):
        """{name: restarts} of the nodes that were restarted."""
        return {name: node.restarts for name, node in self._nodes.items() if node.restarts}
