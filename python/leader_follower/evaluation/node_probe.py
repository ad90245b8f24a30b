"""Probes one ROS node the way `rosnode ping` does: its address from the master, then an
XML-RPC getPid call on it with a short timeout (ROS edge of node_watch)."""
import http.client
import socket
import xmlrpc.client

from leader_follower.evaluation.node_watch import BUSY, DOWN, UP

TIMEOUT = 2.0  # s of wall time for one answer


class _Transport(xmlrpc.client.Transport):
    def make_connection(self, host):
        connection = super().make_connection(host)
        connection.timeout = TIMEOUT
        return connection


def probe_node(master, name):
    """(UP, DOWN or BUSY, the node's XML-RPC address or None, its process id or None)."""
    try:
        address = master.lookupNode(name)
    except Exception:  # rosgraph.MasterError (not registered), or the master is gone
        return DOWN, None, None
    try:
        answer = xmlrpc.client.ServerProxy(address, transport=_Transport()).getPid(
            master.caller_id)
    except (ConnectionRefusedError, ConnectionResetError, http.client.RemoteDisconnected,
            xmlrpc.client.ProtocolError):
        return DOWN, address, None
    except (socket.timeout, TimeoutError, OSError):
        return BUSY, address, None
    pid = answer[2] if isinstance(answer, (list, tuple)) and len(answer) == 3 else None
    return UP, address, pid if isinstance(pid, int) else None
