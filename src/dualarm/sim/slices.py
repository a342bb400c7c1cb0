"""The compiled loop run in slices: one run, or a batch of runs over threads.

The compiled slice ``run_slice`` (:mod:`dualarm.sim.period`) runs the periods k0 .. k1 - 1 of
one run and returns; :class:`SliceRunner` calls it slice after slice (:data:`SLICE_TIME` of
simulated time each, at most :data:`SLICE_STEPS` RK4 steps), so that Python can look at its
signals (Ctrl-C) between two slices and a live view can draw a run as it grows. A batch runs
each of its runs through the same single-run kernel, on that run's own records, rows and carry,
spread over threads (``batch_threads``; the kernel releases the GIL), so a batch reproduces the
single runs bit for bit and compiles nothing of its own.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from dualarm.base import jit as _jit
from dualarm.base import validate as _validate
from dualarm.base.jit import run_of
from dualarm.sim.period import CARRY_WIDTH, initial_carry, run_slice
from dualarm.sim.result import RUNNING

__all__ = [
    "SLICE_TIME",
    "SLICE_STEPS",
    "slice_samples",
    "SliceRunner",
]


def batch_threads() -> int:
    """Threads a batch spreads its runs over: numba's ``NUMBA_NUM_THREADS`` (default: every
    core) under the JIT, 1 without it (plain Python holds the GIL)."""
    if not _jit.JIT_ENABLED:
        return 1
    import numba

    return max(1, int(numba.config.NUMBA_NUM_THREADS or os.cpu_count() or 1))


#: The batch threads: (process id, pool), made on first use (a forked child makes its own).
_POOL: tuple[int, ThreadPoolExecutor] | None = None


def _pool() -> ThreadPoolExecutor:
    global _POOL
    if _POOL is None or _POOL[0] != os.getpid():
        _POOL = (
            os.getpid(),
            ThreadPoolExecutor(batch_threads(), thread_name_prefix="dualarm-batch"),
        )
    return _POOL[1]


def run_batch_slice(k0, k1, n, Ts, plants, ctrls, force_limit, out, carry, rows, status) -> None:
    """``run_slice`` for every run b of a batch that is still running (``status[b]`` is
    :data:`dualarm.sim.result.RUNNING`), the runs spread over :func:`batch_threads` threads.

    ``plants[b]`` and ``ctrls[b]`` are run b's records (``dualarm.base.jit.run_of`` of the
    batch's), ``out`` is (runs, n, ROW_WIDTH), ``carry`` (runs, CARRY_WIDTH); ``rows`` and
    ``status`` (runs,) are updated. Each run is the single-run kernel, compiled once for
    :func:`dualarm.simulate` too, on its own records and on its own rows and carry (views of the
    batch's arrays), so a batch reproduces the single runs bit for bit; ``run_slice`` releases
    the GIL, so the threads run on all cores.
    """
    active = [b for b in range(len(plants)) if status[b] == RUNNING]

    def work(runs) -> None:
        for b in runs:
            rows[b], status[b] = run_slice(k0, k1, n, Ts, plants[b], ctrls[b], force_limit[b],
                                           out[b], carry[b])  # fmt: skip

    threads = min(batch_threads(), len(active))
    if threads <= 1:
        work(active)
        return
    # every thread takes every threads-th run: runs that stop early spread over the threads
    for done in [_pool().submit(work, active[i::threads]) for i in range(threads)]:
        done.result()


#: Simulated time per slice, s: a compiled call returns this often, so that Python can look at
#: its signals (Ctrl-C) and a live view can draw the run as it grows.
SLICE_TIME = 0.25
#: At most this many RK4 steps (of all runs of a batch together) per slice, so that a slice
#: stays short in wall time whatever the number of substeps and runs (about 1-5 ms per 250).
SLICE_STEPS = 4000


def slice_samples(Ts: float, substeps: int, runs: int = 1, slice_time: float = SLICE_TIME) -> int:
    """Sampling periods per slice: ``slice_time`` of simulated time, or fewer so that a slice
    integrates at most :data:`SLICE_STEPS` RK4 steps of all ``runs`` together (at least 1)."""
    Ts = _validate.real(Ts, "Ts", lo=0.0, lo_open=True)
    substeps = _validate.integer(substeps, "substeps", lo=1, hi=10**6)
    runs = _validate.integer(runs, "runs", lo=1, hi=10**9)
    slice_time = _validate.real(slice_time, "slice_time", lo=0.0, lo_open=True)
    by_time = max(1, int(round(slice_time / Ts)))
    by_work = max(1, SLICE_STEPS // max(1, substeps * runs))
    return min(by_time, by_work)


class SliceRunner:
    """A run (or a batch of runs) of the compiled loop, advanced one slice at a time.

    Parameters
    ----------
    z0 : ndarray (8,) or (runs, 8)
        The initial plant states.
    f_d0 : ndarray (4,) or (runs, 4)
        The force the sensor reads at t = 0 (f_d(0)).
    n : int
        Samples of the run(s).
    Ts : float
        Control period, s.
    plant, ctrl : records
        One run's :class:`dualarm.sim.loop.PlantData` and controller record, or the batch's
        (every field with the runs along its leading axis).
    force_limit : float or ndarray (runs,)
    out : ndarray (n, ROW_WIDTH) or (runs, n, ROW_WIDTH)
        The rows, written as the run advances.
    per_slice : int
        Sampling periods per slice (:func:`slice_samples`).

    Attributes
    ----------
    k : int
        The next period to run (all runs of a batch advance together).
    rows, status : int or ndarray (runs,)
        Rows written so far and the stop code (:data:`dualarm.sim.result.RUNNING` while running).
    """

    def __init__(self, z0, f_d0, n, Ts, plant, ctrl, force_limit, out, per_slice):
        self.batch = out.ndim == 3
        runs = out.shape[0] if self.batch else 1
        self.carry = np.zeros((runs, CARRY_WIDTH))
        z0 = np.asarray(z0, dtype=float).reshape(runs, 8)
        f_d0 = np.asarray(f_d0, dtype=float).reshape(runs, 4)
        for b in range(runs):
            initial_carry(self.carry[b], z0[b], f_d0[b])
        if self.batch:  # each run's own records, taken once for the whole run
            self.plants = [run_of(plant, b) for b in range(runs)]
            self.ctrls = [run_of(ctrl, b) for b in range(runs)]
        else:
            self.carry = self.carry[0]
        self.n, self.Ts, self.plant, self.ctrl, self.out = n, float(Ts), plant, ctrl, out
        self.force_limit = force_limit if self.batch else float(force_limit)
        self.per_slice = max(1, int(per_slice))
        self.k = 0
        self.rows = np.zeros(runs, dtype=np.int64) if self.batch else 0
        self.status = np.full(runs, RUNNING, dtype=np.int64) if self.batch else RUNNING

    @property
    def running(self) -> bool:
        """True while a run has periods left."""
        return bool(np.any(np.asarray(self.status) == RUNNING))

    def advance(self) -> bool:
        """Run one slice; True while a run goes on."""
        if not self.running:
            return False
        k1 = min(self.k + self.per_slice, self.n)
        if self.batch:
            run_batch_slice(self.k, k1, self.n, self.Ts, self.plants, self.ctrls,
                            self.force_limit, self.out, self.carry, self.rows,
                            self.status)  # fmt: skip
        else:
            self.rows, self.status = run_slice(self.k, k1, self.n, self.Ts, self.plant, self.ctrl,
                                               self.force_limit, self.out, self.carry)  # fmt: skip
        self.k = k1
        return self.running

    def run(self) -> None:
        """Advance slice by slice to the end (Ctrl-C stops it between two slices)."""
        while self.advance():
            pass
