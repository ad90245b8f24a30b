"""Which of the mission's nodes died: plain logic over probes made by the evaluator.

A probe says a node is 'up' (registered and answering), 'down' (not registered, or its
address refuses connections) or 'busy' (it did not answer in time: not taken as down), with
the address the master has for it and, when it answered, its process id. A node that is
down for longer than `respawn_grace` after it was up has died; one that comes back within
it (roslaunch respawned it), or that answers from another address or process than before,
has restarted. A node never up within
`startup_timeout` of the first probe never started. Times are wall seconds: this is about
processes, not the simulation.
"""
import dataclasses

UP, DOWN, BUSY = 'up', 'down', 'busy'


@dataclasses.dataclass
class _Node:
    seen: bool = False
    address: str = None
    pid: int = None
    down_since: float = None
    restarts: int = 0


class NodeWatch:
    def __init__(self, names, startup_timeout, respawn_grace):
        self.names = list(names)
        self.startup_timeout = startup_timeout
        self.respawn_grace = respawn_grace
        self._nodes = {name: _Node() for name in self.names}
        self._start = None

    def update(self, now, name, state, address=None, may_exit=False, pid=None):
        """Takes one probe of `name`; returns a text when the node has died or never
        started, None otherwise. `may_exit`: the node has finished its job, and its exit
        is not a death."""
        if self._start is None:
            self._start = now
        node = self._nodes[name]
        if state == DOWN:
            return self._down(now, name, node, may_exit)
        if not node.seen:
            if state == UP:
                node.seen, node.address, node.pid = True, address, pid
            return None
        moved = None not in (address, node.address) and address != node.address
        reborn = None not in (pid, node.pid) and pid != node.pid
        if moved or reborn or (state == UP and node.down_since is not None):
            node.restarts += 1
            node.down_since, node.address, node.pid = None, address or node.address, pid
        if state == UP:
            node.down_since, node.pid = None, pid
        return None

    def _down(self, now, name, node, may_exit):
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

    def status(self):
        """{'up': [...], 'down': [...], 'not_seen': [...], 'restarts': {name: n}}: the
        nodes that were up at their latest probe (or busy after being up), down within
        their grace, not yet seen up; and the restarts so far."""
        up = [n for n, node in self._nodes.items() if node.seen and node.down_since is None]
        return {'up': up, 'down': self.down(),
                'not_seen': [n for n, node in self._nodes.items() if not node.seen],
                'restarts': self.restarts()}

    def restarts(self):
        """{name: restarts} of the nodes that were restarted."""
        return {name: node.restarts for name, node in self._nodes.items() if node.restarts}
