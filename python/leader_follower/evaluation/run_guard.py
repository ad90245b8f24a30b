"""Runs one command in its own process group and stops the whole group when its own stdin
closes, i.e. when the process that started it has died or asks it to stop; so a run never
outlives the Dask worker that started it.

    python3 -m leader_follower.evaluation.run_guard GRACE COMMAND...

Stopping is SIGINT to the group, then SIGKILL after GRACE seconds. Exit status: the
command's (negative signal numbers as 128 + signal, as a shell reports them).
"""
import os
import signal
import subprocess
import sys
import threading


def stop_group(process, grace):
    """SIGINT to the process group of `process`, then SIGKILL if it is still up."""
    for sig, wait in ((signal.SIGINT, grace), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(wait)
            return
        except subprocess.TimeoutExpired:
            continue


def main(argv):
    grace, command = float(argv[0]), argv[1:]
    children = []

    def stop(*_):
        threading.Thread(target=stop_group, args=(children[0], grace), daemon=True).start()

    # Handlers before the child starts, so that it begins with the default ones even when
    # this process was started with SIGINT ignored (a worker of run_trials' LocalCluster).
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, stop)
    children.append(subprocess.Popen(command, stdin=subprocess.DEVNULL,
                                     start_new_session=True))

    def stop_when_stdin_closes():
        while os.read(0, 4096):   # unbuffered: no lock held at interpreter shutdown
            pass
        stop_group(children[0], grace)

    threading.Thread(target=stop_when_stdin_closes, daemon=True).start()
    status = children[0].wait()
    return 128 - status if status < 0 else status


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
