"""Where the runs of a sweep execute: this process, local worker processes, or a Dask cluster.

Every backend takes prepared tasks and yields :class:`~bt_linebot.sweep.spec.RunRecord` objects as
runs finish (not in task order). A run that raises is a record with ``error`` set. A worker process
that dies costs the runs it had in flight: they are retried once, then recorded as errors.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections import deque
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from bt_linebot.errors import InputError
from bt_linebot.scenario.world import World
from bt_linebot.sweep.spec import RunRecord, Task
from bt_linebot.sweep.worker import error_record, execute

DASK_EXTRA = "bt-linebot[dask]"
DIED = "the worker process running it died, and died again when the run was retried alone"


class Backend(Protocol):
    """Runs prepared tasks and yields their records as they finish."""

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        """Yield one record per task, in completion order.

        Args:
            tasks: The runs.
            worlds: Compiled scenarios by digest (a backend may ship them instead of recompiling).
        """
        ...

    def close(self) -> None:
        """Release workers, clusters and connections."""
        ...


class _Closing:
    """``with backend:`` closes it."""

    def close(self) -> None:
        pass

    def __enter__(self) -> Any:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class InProcessBackend(_Closing):
    """Runs tasks one after another in the calling process (tests, the shrinker, a debugger)."""

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        for task in tasks:
            yield execute(task, worlds.get(task.scenario_digest))


def default_workers() -> int:
    """Worker processes when ``--workers`` is not given: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _ignore_interrupts() -> None:
    """In a worker: Ctrl-C is the parent's to handle (it stops the workers), not a traceback per worker."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class LocalBackend(_Closing):
    """``workers`` local processes (spawned, so nothing of the parent's state leaks into a run).

    At most one run per worker is in flight, so when the pool breaks (a worker was killed) the
    runs lost are exactly those in flight. Each is retried once on a fresh pool, alone, so that a
    run that kills its worker again is told apart from the runs that only shared the pool with it:
    it is recorded as an error, and they complete.
    """

    def __init__(self, workers: int | None = None) -> None:
        self.workers = workers or default_workers()
        self._executor: ProcessPoolExecutor | None = None

    def _pool(self) -> ProcessPoolExecutor:
        if self._executor is None:
            self._executor = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"),
                                                 initializer=_ignore_interrupts)
        return self._executor

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        pending: deque[tuple[Task, int]] = deque((task, 0) for task in tasks)
        in_flight: dict[Future[RunRecord], tuple[Task, int]] = {}
        try:
            while pending or in_flight:
                pool = self._pool()
                while pending and len(in_flight) < self.workers:
                    retry = pending[0][1] > 0
                    if retry and in_flight:
                        break  # a retry runs alone
                    task, attempt = pending.popleft()
                    in_flight[pool.submit(execute, task)] = (task, attempt)
                    if retry:
                        break
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                lost: list[tuple[Task, int]] = []
                for future in done:
                    task, attempt = in_flight.pop(future)
                    try:
                        yield future.result()
                    except BrokenProcessPool:
                        lost.append((task, attempt))
                    except Exception as error:  # noqa: BLE001 -- the record itself failed to come back (pickling, ...)
                        yield error_record(task, f"{type(error).__name__}: {error}")
                if lost:
                    # Every run still in flight went down with the pool.
                    lost.extend(in_flight.values())
                    in_flight.clear()
                    self._discard()
                    for task, attempt in reversed(lost):
                        if attempt >= 1:
                            yield error_record(task, DIED)
                        else:
                            pending.appendleft((task, attempt + 1))
        finally:
            if in_flight:  # interrupted: do not wait for runs nobody will read
                self._discard()

    def _discard(self) -> None:
        executor, self._executor = self._executor, None
        if executor is None:
            return
        processes = getattr(executor, "_processes", None) or {}
        for process in list(processes.values()):
            if process.is_alive():
                process.terminate()
        executor.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        executor, self._executor = self._executor, None
        if executor is not None:
            executor.shutdown(wait=True, cancel_futures=True)


class DaskBackend(_Closing):
    """A Dask distributed scheduler: ``tcp://host:8786``, or ``"local"`` for a ``LocalCluster``.

    The compiled worlds and tree texts travel with the work, so workers need bt-linebot installed
    (the same version) but not the scenario or tree files. Dask reschedules the runs of a worker
    that dies; a run whose worker died twice comes back as ``KilledWorker`` and is recorded as an
    error.

    Raises:
        InputError: Dask is not installed (naming the extra), or the scheduler cannot be reached.
    """

    def __init__(self, address: str, workers: int | None = None, *, timeout: float = 10.0) -> None:
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError:
            raise InputError.single("--dask", 0, 0, f"Dask is not installed: pip install '{DASK_EXTRA}'") from None
        self.address = address
        self._cluster: Any = None
        try:
            if address == "local":
                # A run that took its worker down is retried once (Dask's default would be 3 times).
                with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
                    self._cluster = LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1,
                                                 processes=True, dashboard_address=None)
                self.client = Client(self._cluster, timeout=timeout)
            else:
                self.client = Client(address, timeout=timeout)
        except Exception as error:  # noqa: BLE001 -- OSError, TimeoutError, ValueError for a malformed address, ...
            self.close()
            where = "start a local Dask cluster" if address == "local" else f"reach the Dask scheduler at {address}"
            raise InputError.single("--dask", 0, 0, f"cannot {where}: {error}") from None

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        from distributed import as_completed

        shipped = {digest: self.client.scatter(world, hash=False) for digest, world in worlds.items()}
        futures = {self.client.submit(execute, task, shipped.get(task.scenario_digest), pure=False): task
                   for task in tasks}
        try:
            for future in as_completed(futures):
                task = futures[future]
                try:
                    yield future.result()
                except Exception as error:  # noqa: BLE001 -- KilledWorker, a lost connection, ...
                    message = (f"{DIED} (Dask KilledWorker)" if type(error).__name__ == "KilledWorker"
                               else f"{type(error).__name__}: {error}")
                    yield error_record(task, message)
                future.release()
        finally:
            for future in futures:
                future.cancel()

    def close(self) -> None:
        client = getattr(self, "client", None)
        if client is not None:
            client.close()
        if self._cluster is not None:
            self._cluster.close()
            self._cluster = None
