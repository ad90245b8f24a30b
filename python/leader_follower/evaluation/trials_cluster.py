"""Runs RunSpecs as tasks on a Dask cluster (a scheduler's address, or a LocalCluster of N
workers on this machine: one code path). A run that crashes, times out or loses its
worker is retried on another worker, up to `retries` times, then reported with its
reasons; Ctrl-C stops the running runs, cancels the queued ones and returns what ended."""
import dataclasses
import logging
import queue
import signal
import time
import uuid

from leader_follower.evaluation.trials import is_success
from leader_follower.evaluation.trials_progress import time_left
from leader_follower.evaluation.trials_task import GRACE, POLL, run_task

STOP_WAIT = GRACE + POLL + 15.0   # s for running runs to end after Ctrl-C


def open_cluster(scheduler, parallel):
    """(client, local cluster or None)."""
    from distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler, timeout=15), None
    # The workers start with SIGINT ignored: Ctrl-C is for run_trials, which stops them.
    handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        cluster = LocalCluster(n_workers=parallel, threads_per_worker=1, processes=True,
                               host='127.0.0.1', dashboard_address='127.0.0.1:0',
                               silence_logs=logging.ERROR)
    finally:
        signal.signal(signal.SIGINT, handler)
    return Client(cluster), cluster


def dashboard_lines(client):
    link = client.dashboard_link
    if not link:
        return []
    try:
        import bokeh  # noqa: F401
        return [f'[run_trials] Dask dashboard: {link}']
    except ImportError:
        workers = link.rsplit('/', 1)[0] + '/info/main/workers.html'
        return [f'[run_trials] Dask dashboard: {link} (its plots need bokeh, which Debian 12 '
                f'does not have); workers and tasks: {workers}']


@dataclasses.dataclass
class Run:
    spec: object
    attempts: list = dataclasses.field(default_factory=list)  # ended attempts
    future: object = None
    key: str = ''
    started: dict = None       # the current attempt's start event
    result: dict = None        # final


def _reason_of_error(future):
    error = future.exception()
    if type(error).__name__ == 'KilledWorker':
        return 'lost its worker'
    return f'task failed: {type(error).__name__}: {error}'


class TrialsOnCluster:
    def __init__(self, client, specs, retries, progress):
        from distributed import Event
        self.client = client
        self.call_id = f'run_trials-{uuid.uuid4().hex[:12]}'
        for spec in specs:
            spec.call_id = self.call_id
        self.runs = [Run(spec) for spec in specs]
        self.by_key = {}
        self.retries = retries
        self.progress = progress
        self.events = queue.Queue()
        self.stop_event = Event(f'{self.call_id}-stop', client=client)
        self.stopping = False
        self.began = time.monotonic()

    def slots(self):
        workers = self.client.scheduler_info().get('workers', {})
        return sum(w.get('nthreads', 1) for w in workers.values()) or 1

    def submit(self, run, avoid=None):
        workers = [a for a in self.client.scheduler_info().get('workers', {}) if a != avoid]
        number = len(run.attempts) + 1
        run.key = f'{self.call_id}-{run.spec.label}-attempt{number}'.replace('/', '-')
        run.started = None
        self.by_key[run.key] = run
        run.future = self.client.submit(run_task, run.spec, run.key, key=run.key, pure=False,
                                        workers=workers or None,
                                        allow_other_workers=bool(workers))

    def run(self):
        """Returns (runs, interrupted)."""
        self.client.subscribe_topic(self.call_id, lambda event: self.events.put(event[1]))
        for run in self.runs:
            self.submit(run)
        try:
            while any(run.result is None for run in self.runs):
                self._step()
                time.sleep(0.5)
        except KeyboardInterrupt:
            self._interrupt()
            return self.runs, True
        finally:
            self.client.unsubscribe_topic(self.call_id)
        return self.runs, False

    def _step(self):
        while not self.events.empty():
            self._started(self.events.get())
        for run in self.runs:
            if run.result is None and run.future.done():
                self._ended(run)
        self._show()

    def _started(self, event):
        run = self.by_key.get(event.get('key'))
        if run is None or run.result is not None or event['key'] != run.key:
            return
        if run.started is not None:   # the scheduler moved it: its worker was lost
            self._attempt_over(run, run.started, 'lost its worker')
            if len(run.attempts) > self.retries:
                run.future.cancel()
                self._final(run, None)
                return
        run.started = dict(event, worker=event.get('name'))  # the scheduler's 'worker': address

    def _attempt_over(self, run, started, reason):
        where = started or {}
        run.attempts.append({'worker': where.get('worker'), 'host': where.get('host'),
                             'address': where.get('address'), 'reason': reason})
        self.progress.message(f"[run_trials] {run.spec.label} (seed {run.spec.seed}) on "
                              f"{where.get('host', '?')}/{where.get('worker', '?')}: {reason}"
                              + ('' if len(run.attempts) > self.retries else ', retrying'))

    def _ended(self, run):
        future = run.future
        if future.status == 'finished':
            result = future.result()
            reason = result['reason']
            started = {'worker': result['worker'], 'host': result['host'],
                       'address': result['worker_address']}
        elif future.status == 'cancelled':
            result, reason, started = None, 'cancelled', run.started
        else:
            result, reason, started = None, _reason_of_error(future), run.started
        if reason is None or self.stopping or reason == 'cancelled':
            self._final(run, result, None if result else reason)
            return
        self._attempt_over(run, started, reason)
        if len(run.attempts) > self.retries:
            self._final(run, result)
        else:
            self.submit(run, avoid=(started or {}).get('address'))

    def _final(self, run, result, reason=None):
        if result is None:
            where = run.started or {}
            result = {'run': run.spec.index, 'seed': run.spec.seed,
                      'combination': run.spec.combination, 'worker': where.get('worker'),
                      'host': where.get('host'), 'worker_address': where.get('address'),
                      'outcome': 'error', 'metrics': None,
                      'reason': reason or (run.attempts[-1]['reason'] if run.attempts
                                           else None)}
        result['attempts'] = run.attempts
        run.result = result
        line = (f"[run_trials] {run.spec.label} (seed {run.spec.seed}): {result['outcome']}"
                + (f" ({result['reason']})" if result.get('reason') else ''))
        if result.get('wall_time_total') is not None:
            line += f", {result['wall_time_total']:.1f} s wall"
        rtf = (result.get('metrics') or {}).get('real_time_factor')
        if rtf:
            line += f', real-time factor {rtf:.2f}'
        if result.get('host'):
            line += f", on {result['host']}/{result['worker']}"
        if result.get('log'):
            line += f", log {result['log']}"
        self.progress.message(line)

    def _show(self):
        ended = [run.result for run in self.runs if run.result is not None]
        now = time.time()
        running = [run for run in self.runs if run.result is None and run.started]
        queued = sum(1 for run in self.runs if run.result is None and not run.started)
        walls = [r['wall_time_total'] for r in ended if r.get('wall_time_total')]
        left = time_left(queued, [now - run.started['time'] for run in running], walls,
                         self.slots())
        failed = sum(1 for r in ended if not is_success(r.get('metrics')))
        retried = sum(1 for run in self.runs if run.attempts)
        self.progress.update(len(ended), len(running), failed, retried, left)

    def _interrupt(self):
        """Stops what runs, cancels what waits; keeps what has ended."""
        waiting = [run for run in self.runs if run.result is None]
        self.progress.message(f'[run_trials] interrupted: stopping {len(waiting)} runs that '
                              'have not ended (Ctrl-C again to leave them)')
        self.stopping = True
        try:
            self.stop_event.set()
            while not self.events.empty():
                self._started(self.events.get())
            self.client.cancel([run.future for run in waiting if not run.started])
            deadline = time.monotonic() + STOP_WAIT
            while time.monotonic() < deadline and not all(
                    run.future.done() for run in waiting):
                time.sleep(0.5)
        except KeyboardInterrupt:
            pass
        for run in waiting:
            ended = run.future.result() if run.future.status == 'finished' else {}
            if ended.get('reason', 'stopped') is None:   # it ended before it was stopped
                run.result = dict(ended, attempts=run.attempts)
                continue
            where = run.started or {}
            run.result = {'worker': where.get('worker'), 'host': where.get('host'),
                          'worker_address': where.get('address')}
            run.result.update({k: v for k, v in ended.items() if k != 'metrics'})
            run.result.update({'run': run.spec.index, 'seed': run.spec.seed,
                               'combination': run.spec.combination, 'outcome': 'cancelled',
                               'reason': 'stopped: run_trials was interrupted',
                               'attempts': run.attempts, 'metrics': None})
        self.client.cancel([run.future for run in waiting])
