"""Many runs in one compiled call: :func:`simulate_batch`, and its scale-out over an executor.

Each run of a batch is the kernel of :func:`dualarm.simulate` (``run_slice``, compiled once
for both) on its own inputs, the runs spread over the cores (threads, as the kernel releases
the GIL: ``run_batch_slice``), slice by slice, so a batch reproduces the single
runs bit for bit and Ctrl-C stops it between two slices. Given a ``concurrent.futures``
executor, the runs travel in chunks (:func:`batch_chunk`, :func:`map_chunks`), each chunk one
in-process batch. ``benchmarks/`` times both.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor

import numpy as np

from dualarm.base import validate as _validate
from dualarm.base.cold_start import compile_notice
from dualarm.sim.loop import controller_data, initial_plant_state, plant_data
from dualarm.sim.result import ROW_WIDTH, SimResult, result_from_rows, sample_count
from dualarm.sim.scenario import Scenario, desired_force_kernel
from dualarm.sim.slices import SliceRunner, slice_samples

__all__ = [
    "simulate_batch",
    "stack_runs",
    "batch_chunk",
    "check_executor",
    "check_start_method",
    "map_chunks",
    "DEFAULT_CHUNK",
]


def stack_runs(records):
    """The batch record of per-run records: one record of the same type whose fields stack the
    records' fields along a new first axis (integer fields as int64, the others as float64,
    C-contiguous); ``dualarm.base.jit.run_of`` takes run ``b`` back out of it.

    Parameters
    ----------
    records : sequence of PlantData or ControllerData
        Records of one type, one per run.
    """
    _validate.instance(records, "records", (list, tuple))
    if not records or not all(
        type(r) is type(records[0]) and isinstance(r, tuple) for r in records
    ):
        raise TypeError(
            "records must be a non-empty sequence of records (named tuples) of one type, got "
            f"{[type(r).__name__ for r in records[:3]]}"
        )
    fields = []
    for values in zip(*records, strict=True):
        a = np.asarray(values)
        dtype = np.int64 if np.issubdtype(a.dtype, np.integer) else np.float64
        fields.append(np.ascontiguousarray(a, dtype=dtype))
    return type(records[0])(*fields)


def _check_scenarios(scenarios) -> list:
    if isinstance(scenarios, Scenario):
        raise TypeError("scenarios must be a sequence of Scenario objects; use simulate() for one")
    if isinstance(scenarios, (str, bytes)):
        raise TypeError(f"scenarios must be a sequence of Scenario objects, got {scenarios!r}")
    try:
        scenarios = list(scenarios)
    except TypeError:
        raise TypeError(
            f"scenarios must be a sequence of Scenario objects, got {type(scenarios).__name__}"
        ) from None
    if not scenarios:
        raise ValueError("scenarios must hold at least one Scenario, got an empty sequence")
    for i, sc in enumerate(scenarios):
        if not isinstance(sc, Scenario):
            raise TypeError(f"scenarios[{i}] must be a dualarm Scenario, got {type(sc).__name__}")
    Ts = scenarios[0].Ts
    for i, sc in enumerate(scenarios):
        if sc.Ts != Ts:
            raise ValueError(
                f"scenarios must share Ts (the sampling instants): scenarios[{i}].Ts = {sc.Ts} "
                f"differs from scenarios[0].Ts = {Ts}"
            )
    return scenarios


def _batch_run(scenarios: list, t_final: float, copy: bool) -> list[SimResult]:
    """One compiled batch call over checked ``scenarios``; ``copy`` gives each result its own
    arrays instead of views into the batch buffer."""
    Ts = float(scenarios[0].Ts)
    t_final, n = sample_count(t_final, Ts, len(scenarios))
    nb = len(scenarios)
    # np.empty, not zeros: only the rows the loop writes are returned, and zeroing a buffer of
    # this size costs more page faults than a short run
    out = np.empty((nb, n, ROW_WIDTH))
    # the setup calls small kernels too: one notice for all that the first batch compiles
    with compile_notice("simulate_batch", "the batch kernel (runs spread over the cores)"):
        plant = stack_runs([plant_data(sc) for sc in scenarios])
        ctrl = stack_runs([controller_data(sc) for sc in scenarios])
        z0 = np.stack([initial_plant_state(sc) for sc in scenarios])
        force_limit = np.array([float(sc.force_limit) for sc in scenarios])
        f_d0 = np.stack([desired_force_kernel(0.0, traj) for traj in plant.traj])
        per_slice = slice_samples(Ts, int(np.max(plant.substeps)), nb)
        run = SliceRunner(z0, f_d0, n, Ts, plant, ctrl, force_limit, out, per_slice)
        run.advance()
    run.run()
    return [
        result_from_rows(out[b], int(run.rows[b]), int(run.status[b]), n, sc, copy=copy)
        for b, sc in enumerate(scenarios)
    ]


def batch_chunk(scenarios: list, t_final: float) -> list[SimResult]:
    """The unit of work :func:`simulate_batch` submits to an executor: one in-process batch of
    ``scenarios`` whose results own their arrays (small pickles, no shared buffer)."""
    return _batch_run(_check_scenarios(scenarios), t_final, copy=True)


def check_start_method(executor) -> None:
    """Refuse a process pool whose workers start by ``fork``, before any worker starts.

    A forked child inherits a copy of this process's state without its threads (the batch's
    threads, and the state of any threading library a compiled function started, such as GNU
    OpenMP, whose forked children crash with "fork() called from a process already using GNU
    OpenMP" and leave the pool ``BrokenProcessPool``): a child may then wait on a lock that no
    thread of it will release.
    ``fork`` is the default start method on Linux up to Python 3.13, so a default
    ``ProcessPoolExecutor()`` is refused too; ``spawn`` and ``forkserver`` workers start from a
    fresh interpreter and are safe.

    Raises
    ------
    ValueError
        If ``executor`` is a ``ProcessPoolExecutor`` whose start method is ``fork``.
    """
    if executor is not None:
        _validate.instance(executor, "executor", Executor)
    if not isinstance(executor, ProcessPoolExecutor):
        return
    # The pool's multiprocessing context has no public accessor; ProcessPoolExecutor has
    # stored it as _mp_context (the default context when none was given) since Python 3.7.
    context = getattr(executor, "_mp_context", None)
    method = (context or multiprocessing).get_start_method()
    if method == "fork":
        raise ValueError(
            "executor is a ProcessPoolExecutor whose workers start by fork, which crashes them "
            "(BrokenProcessPool) once this process has run a compiled simulation: make it "
            "with ProcessPoolExecutor(mp_context=multiprocessing.get_context('spawn')) "
            "(or 'forkserver')"
        )


def check_executor(executor, progress, chunk) -> int | None:
    """Check the scale-out arguments of :func:`simulate_batch`; return ``chunk`` as an int."""
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(
            "executor must be a concurrent.futures.Executor (e.g. ProcessPoolExecutor or "
            f"dask.distributed.Client.get_executor()) or None, got {type(executor).__name__}"
        )
    check_start_method(executor)
    if progress is not None and not callable(progress):
        raise TypeError(
            f"progress must be a callable progress(done, total) or None, got {progress!r}"
        )
    if chunk is None:
        return None
    if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise ValueError(f"chunk must be an integer >= 1 (runs per call) or None, got {chunk!r}")
    return int(chunk)


def map_chunks(
    fn: Callable, parts: list, args: tuple, executor=None, progress=None, sizes=None
) -> list:
    """``[fn(part, *args) for part in parts]``, on ``executor`` when given, in order.

    With an executor every part is submitted at once and the results are collected in the
    order of ``parts``. ``progress(done, total)`` is called after each part, with ``done`` the
    sum of ``sizes`` (default ``len(part)``) of the parts finished so far.
    """
    if not callable(fn):
        raise TypeError(f"fn must be callable, got {type(fn).__name__}")
    _validate.instance(parts, "parts", list)
    _validate.instance(args, "args", tuple)
    check_executor(executor, progress, None)
    sizes = [len(p) for p in parts] if sizes is None else list(sizes)
    total, done, out = sum(sizes), 0, []
    if executor is None:
        results = (fn(part, *args) for part in parts)
    else:
        futures = [executor.submit(fn, part, *args) for part in parts]
        results = (f.result() for f in futures)
    for size, result in zip(sizes, results, strict=True):
        out.append(result)
        done += size
        if progress is not None:
            progress(done, total)
    return out


#: Runs per chunk when :func:`simulate_batch` gets an executor or a progress callback but no
#: ``chunk``.
DEFAULT_CHUNK = 16


def simulate_batch(
    scenarios,
    t_final: float,
    executor: Executor | None = None,
    progress: Callable[[int, int], object] | None = None,
    chunk: int | None = None,
) -> list[SimResult]:
    """Simulate many scenarios together: one compiled call, the runs spread over the cores.

    Every run is the same computation as :func:`dualarm.simulate` (the same compiled kernel on
    its own inputs), so each result equals the corresponding single run; the scenarios may differ
    in anything (plant, estimates, disturbances, gains, trajectory, substeps, initial error) except
    the control period, so that all runs share the sampling instants.

    Parameters
    ----------
    scenarios : sequence of Scenario
        At least one; all with the same ``Ts``.
    t_final : float
        Final time, s, >= Ts, common to all runs. The output of all runs together, ``ROW_WIDTH``
        x 8 bytes per sample and run, may take at most :func:`output_limit_bytes`.
    executor : concurrent.futures.Executor, optional
        Runs the chunks (a ``ProcessPoolExecutor``, or ``client.get_executor()`` of a
        dask.distributed ``Client`` to spread them over machines); each chunk is one
        in-process batch (:func:`batch_chunk`), so the results are those of the in-process
        batch, bit for bit. Default: in this process. A process pool must start its workers
        by ``spawn`` or ``forkserver``:
        ``ProcessPoolExecutor(mp_context=multiprocessing.get_context("spawn"))``. A pool that
        forks (the default ``ProcessPoolExecutor()`` on Linux up to Python 3.13) is refused
        before any worker starts (:func:`check_start_method`): forked workers crash once this
        process has run a compiled batch.
    progress : callable, optional
        ``progress(done, total)`` after each chunk, with the number of runs done so far.
    chunk : int, optional
        Runs per chunk; default all in one call, or ``DEFAULT_CHUNK`` when ``executor`` or
        ``progress`` is given.

    Returns
    -------
    list of SimResult
        In the order of ``scenarios``. In one call their arrays are views into one buffer of
        shape (len(scenarios), N, 44) (no copies: a batch of 64 paper runs of 8 s holds
        180 MB); from chunks, views into each chunk's buffer, or own arrays from an executor.

    Raises
    ------
    TypeError
        If ``scenarios`` is not a sequence of Scenario objects, ``executor`` not an Executor or
        ``progress`` not callable.
    ValueError
        If ``scenarios`` is empty or the scenarios do not share ``Ts``, ``t_final`` <= 0 or
        too long for the memory, ``chunk`` < 1, or ``executor`` a process pool that forks.
    """
    scenarios = _check_scenarios(scenarios)
    chunk = check_executor(executor, progress, chunk)
    t_final, _ = sample_count(t_final, scenarios[0].Ts, len(scenarios))
    if executor is None and progress is None and chunk is None:
        return _batch_run(scenarios, t_final, copy=False)
    size = DEFAULT_CHUNK if chunk is None else chunk
    parts = [scenarios[i : i + size] for i in range(0, len(scenarios), size)]
    if executor is None:
        chunks = map_chunks(_batch_run, parts, (t_final, False), None, progress)
    else:
        chunks = map_chunks(batch_chunk, parts, (t_final,), executor, progress)
    return [r for part in chunks for r in part]
