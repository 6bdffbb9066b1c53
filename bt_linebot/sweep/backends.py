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

    Each worker has one run going and one queued (so it never waits for the parent between runs).
    When the pool breaks (a worker was killed) every run in flight is lost with it. Those runs are
    played again one at a time on fresh pools, which tells the run that kills its worker from the
    runs that only shared the pool with it: a run that takes its worker down while alone is
    retried once, and recorded as an error if it does so again; the others complete.
    """

    QUEUED_PER_WORKER = 2
    """Runs submitted per worker at a time: the one it runs and the next."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = workers or default_workers()
        self._executor: ProcessPoolExecutor | None = None

    def _pool(self) -> ProcessPoolExecutor:
        if self._executor is None:
            self._executor = ProcessPoolExecutor(
                self.workers, mp_context=multiprocessing.get_context("spawn"), initializer=_ignore_interrupts
            )
        return self._executor

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        # Each entry: the task, how many times it took its worker down while running alone, and
        # whether it must run alone (it was in flight when a pool broke).
        pending: deque[tuple[Task, int, bool]] = deque((task, 0, False) for task in tasks)
        in_flight: dict[Future[RunRecord], tuple[Task, int, bool]] = {}
        try:
            while pending or in_flight:
                pool = self._pool()
                while pending and len(in_flight) < self.workers * self.QUEUED_PER_WORKER:
                    alone = pending[0][2]
                    if alone and in_flight:
                        break
                    entry = pending.popleft()
                    in_flight[pool.submit(execute, entry[0])] = entry
                    if alone:
                        break
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                broken = False
                for future in done:
                    entry = in_flight.pop(future)
                    try:
                        yield future.result()
                    except BrokenProcessPool:
                        broken = True
                        in_flight[future] = entry  # lost with the others, handled below
                    except Exception as error:  # noqa: BLE001 -- the record itself failed to come back (pickling, ...)
                        yield error_record(entry[0], f"{type(error).__name__}: {error}")
                if broken:
                    lost = list(in_flight.values())
                    in_flight.clear()
                    self._discard()
                    if len(lost) == 1 and lost[0][2]:
                        # It ran alone: it took its worker down. Once is retried; twice is an error.
                        task, deaths, _ = lost[0]
                        if deaths >= 1:
                            yield error_record(task, DIED)
                        else:
                            pending.appendleft((task, deaths + 1, True))
                    else:
                        # Which of them did it is unknown: each runs again, alone, uncharged.
                        for task, deaths, _ in reversed(lost):
                            pending.appendleft((task, deaths, True))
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
            raise InputError.single(
                "--dask", 0, 0, f"Dask is not installed: pip install '{DASK_EXTRA}'"
            ) from None
        self.address = address
        self._cluster: Any = None
        try:
            if address == "local":
                # A run that took its worker down is retried once (Dask's default would be 3 times).
                with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
                    self._cluster = LocalCluster(
                        n_workers=workers or default_workers(),
                        threads_per_worker=1,
                        processes=True,
                        dashboard_address=None,
                    )
                self.client = Client(self._cluster, timeout=timeout)
            else:
                self.client = Client(address, timeout=timeout)
        except Exception as error:  # noqa: BLE001 -- OSError, TimeoutError, ValueError for a malformed address, ...
            self.close()
            where = (
                "start a local Dask cluster"
                if address == "local"
                else f"reach the Dask scheduler at {address}"
            )
            raise InputError.single("--dask", 0, 0, f"cannot {where}: {error}") from None

    def run(self, tasks: Sequence[Task], worlds: dict[str, World]) -> Iterator[RunRecord]:
        from distributed import as_completed

        shipped = {digest: self.client.scatter(world, hash=False) for digest, world in worlds.items()}
        futures = {
            self.client.submit(execute, task, shipped.get(task.scenario_digest), pure=False): task
            for task in tasks
        }
        try:
            for future in as_completed(futures):
                task = futures[future]
                try:
                    yield future.result()
                except Exception as error:  # noqa: BLE001 -- KilledWorker, a lost connection, ...
                    message = (
                        f"{DIED} (Dask KilledWorker)"
                        if type(error).__name__ == "KilledWorker"
                        else f"{type(error).__name__}: {error}"
                    )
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
