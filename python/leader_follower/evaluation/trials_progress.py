"""The progress line of run_trials: runs done, running, failed, and the time left; one line
rewritten in place on a terminal, a plain line per change otherwise (logs, CI)."""
import sys


def time_left(queued, running_elapsed, wall_times, slots):
    """Seconds until the last run ends, or None before the first run has ended: each queued
    run takes the mean wall time of the ended ones, each running one the rest of it, spread
    over `slots` runs at a time."""
    if not wall_times:
        return None
    mean = sum(wall_times) / len(wall_times)
    work = queued * mean + sum(max(mean - elapsed, 0.0) for elapsed in running_elapsed)
    return work / max(slots, 1)


def format_duration(seconds):
    if seconds is None:
        return 'time left: after the first run'
    seconds = int(round(seconds))
    if seconds >= 3600:
        return f'~{seconds // 3600} h {seconds % 3600 // 60:02d} min left'
    if seconds >= 60:
        return f'~{seconds // 60} min {seconds % 60:02d} s left'
    return f'~{seconds} s left'


class Progress:
    def __init__(self, total, stream=None):
        self.total = total
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self._line = ''
        self._counts = None

    def update(self, done, running, failed, retried, seconds_left):
        counts = (done, running, failed, retried)
        line = (f'[run_trials] {done}/{self.total} done, {running} running, {failed} failed'
                + (f', {retried} retried' if retried else '')
                + f', {format_duration(seconds_left)}')
        if self.tty:
            self.stream.write('\r\x1b[K' + line)
            self.stream.flush()
        elif counts != self._counts:
            print(line, file=self.stream, flush=True)
        self._line, self._counts = line, counts

    def message(self, text):
        """A line of its own above the progress line."""
        if self.tty:
            self.stream.write('\r\x1b[K' + text + '\n' + self._line)
            self.stream.flush()
        else:
            print(text, file=self.stream, flush=True)

    def close(self):
        if self.tty and self._line:
            self.stream.write('\n')
            self.stream.flush()
