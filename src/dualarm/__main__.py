"""The command line: ``python -m dualarm COMMAND [options]``.

Commands (:data:`COMMANDS`):

* ``precompile``: compiles every entry point the book uses. numba compiles each kernel on its
  first call and caches it on disk (:data:`dualarm.base.jit.CACHE_DIR`); after an install or an
  edit of a kernel module the book's first cells would otherwise wait one to two minutes each
  time an entry point is first met. The step calls each entry point once with small inputs, in
  turn, with a progress bar. The steps come in groups (:class:`Step`) that share compiled
  callees; a group once compiled with this cache is marked done and skipped afterwards.
  ``--jobs N`` compiles the groups not done yet in N processes at once (disjoint groups, so no
  kernel is compiled twice); the book build runs ``precompile --jobs 2`` before it executes
  its chapters (``tools/chapter_cache.py``), so that its two chapter kernels do not compile the
  same kernels side by side. ``--part I/N`` is one of those processes.
* ``montecarlo``: the book's batch studies, the measured reaching time against t_max (26) on
  a grid of lambda_min(R) x eps and the Monte Carlo of the box precision
  (:mod:`dualarm.studies.montecarlo`), printed as a report. ``--quick`` runs the short variant
  the test suite uses, ``--workers N`` spreads the runs over N processes, ``--runs N`` sets the
  number of Monte Carlo runs and ``--quiet`` drops the progress line.

Every setting is an option of the command; nothing is read from the environment. A command is
one function ``command(argv) -> int`` in :data:`COMMANDS`, with its one-line help.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from dualarm.base import validate as _validate

__all__ = [
    "COMMANDS",
    "main",
    "Step",
    "precompile_steps",
    "precompile_parts",
    "missing_steps",
    "precompile",
    "precompile_jobs",
    "precompile_command",
    "montecarlo_command",
    "progress_line",
]


class Step(NamedTuple):
    """One step of ``python -m dualarm precompile``.

    Attributes
    ----------
    what : str
        What it compiles, for the progress bar.
    call : callable
        Calls the entry points once with small inputs.
    group : str
        The steps of one group share compiled callees (the batch kernel calls the single run's
        loop), so one process compiles them all, in order; different groups share none.
    weight : float
        The step's compile time (CPU-s measured on the book's 2-core build machine, from an
        empty cache); it only balances the parts of :func:`precompile_parts`.
    """

    what: str
    call: Callable[[], object]
    group: str
    weight: float


def precompile_steps() -> list[Step]:
    """The :class:`Step` of every compiled entry point the book uses, the longest first.

    Building the list compiles nothing: the inputs that take a compiled call themselves (a
    state on the constraint manifold, and the paper's scenario, whose check of its start pose
    solves for one) are made inside the steps that use them, so that a process compiles only
    its own part (:func:`precompile_parts`), and the build, which asks for the list to see
    what is missing (:func:`missing_steps`), compiles nothing itself."""
    from functools import cache

    import numpy as np

    from dualarm.model import closed_chain, reduced
    from dualarm.model.arm import arm_dynamics, arm_regressor, inverse_kinematics
    from dualarm.model.params import System
    from dualarm.model.plant import constrained_accelerations, manifold_state
    from dualarm.sim.batch import simulate_batch
    from dualarm.sim.loop import simulate
    from dualarm.sim.scenario import paper_scenario
    from dualarm.studies.analysis import arm_inertia_bounds, path_states
    from dualarm.studies.bounds import inertia_bounds
    from dualarm.wall import model as wall_model
    from dualarm.wall.params import WallCase
    from dualarm.wall.sim import simulate_wall

    system = System()  # the paper's robots and object, as in paper_scenario()
    L, geom, beta = system.lengths, system.geom, system.beta
    z6 = np.zeros(6)
    wc = WallCase()

    @cache
    def scenario():  # the paper's (its check of the start pose compiles manifold_state)
        return paper_scenario()

    @cache
    def state():  # (q, q') on the manifold (the first call compiles manifold_state)
        return manifold_state(np.array([-0.5, 0.8]), np.zeros(2), L, geom)

    def kkt():
        q, qd = state()
        return constrained_accelerations(q, qd, z6, z6, beta, L, geom)

    def one_arm():
        q, qd = state()
        return (
            arm_dynamics(q[:3], qd[:3], beta[2:8], L[0], 9.8),
            arm_regressor(q[:3], qd[:3], z6[:3], z6[:3], L[0], 9.8),
            inverse_kinematics(np.array([0.5, 0.6, 0.0]), L[0]),
        )

    def chain():
        q, qd = state()
        return (
            closed_chain.chain_dynamics(q, qd, beta, L, geom),
            closed_chain.constraint_jacobian(q, L, geom),
            reduced.reduced_dynamics(q, qd, beta, L, geom),
            reduced.joint_kinematics(q, qd, L, geom),
        )

    def bounds():
        sc = scenario()
        return (
            inertia_bounds(sc, path_states(sc, np.linspace(0.0, 0.1, 3)).q),
            arm_inertia_bounds(beta[2:8], L[0], n=5),
        )

    def wall():
        wq, wqd = wall_model.manifold_state(wc.arm, wc.wall, 0.0)
        return (
            simulate_wall(wc, 0.01),
            wall_model.constrained_dynamics(wc.arm, wc.wall, wq, wqd, np.zeros(2)),
        )

    return [
        Step("the closed loop of Section IV (simulate)", lambda: simulate(scenario(), 0.01),
             "loop", 52.0),
        Step("the batch of runs over the cores (simulate_batch)",
             lambda: simulate_batch([scenario()] * 2, 0.01), "loop", 1.0),
        Step("the manifold state and the KKT plant (12)-(14)", kkt, "model", 24.0),
        Step("one arm: (34), the regressor (6), the inverse kinematics", one_arm, "model", 2.0),
        Step("the chain (13)-(16) and the reduced model (17)-(21)", chain, "model", 31.0),
        Step("the bounds of Properties 1, 4, 7 and the path states", bounds, "model", 3.0),
        Step("the wall problem's loop and plant (simulate_wall)", wall, "wall", 32.0),
    ]  # fmt: skip


def precompile_parts(steps: list[Step], n: int) -> list[list[Step]]:
    """``steps`` split into ``n`` parts for ``n`` processes: whole groups (:attr:`Step.group`),
    the heaviest group first into the lightest part so far (by :attr:`Step.weight`), each part
    in the steps' order. Parts may be empty (fewer groups than processes)."""
    _validate.instance(steps, "steps", (list, tuple))
    for step in steps:
        _validate.instance(step, "steps entry", Step)
    n = _validate.integer(n, "n", lo=1, hi=64)
    groups: dict[str, list[Step]] = {}
    for step in steps:
        groups.setdefault(step.group, []).append(step)
    parts: list[list[Step]] = [[] for _ in range(n)]
    load = [0.0] * n
    for members in sorted(groups.values(), key=lambda g: -sum(s.weight for s in g)):
        i = load.index(min(load))
        parts[i].extend(members)
        load[i] += sum(s.weight for s in members)
    order = {id(step): k for k, step in enumerate(steps)}
    return [sorted(part, key=lambda s: order[id(s)]) for part in parts]


def _done_marker(group: str):
    """The file that says a group's entry points are compiled in this cache (None without JIT)."""
    from dualarm.base import jit

    return None if jit.CACHE_DIR is None else jit.CACHE_DIR / f".precompiled-{group}"


def missing_steps(steps: list[Step] | None = None) -> list[Step]:
    """The steps (default :func:`precompile_steps`) whose group is not marked compiled in this
    cache yet; none without the JIT."""
    steps = precompile_steps() if steps is None else steps
    missing = []
    for step in steps:
        marker = _done_marker(step.group)
        if marker is not None and not marker.exists():
            missing.append(step)
    return missing


def _bar(done: int, total: int, width: int = 24) -> str:
    filled = round(width * done / total)
    return "[" + "#" * filled + "-" * (width - filled) + f"] {done}/{total}"


def precompile(stream=None, part: tuple[int, int] | None = None) -> float:
    """Compile (or load from the cache) every entry point of :func:`precompile_steps` whose
    group is not done yet (:func:`missing_steps`), printing a progress bar, and mark each group
    done; returns the seconds it took.

    Parameters
    ----------
    stream : file, optional
        Where the progress goes (default ``sys.stdout``).
    part : (int, int), optional
        ``(i, n)``: only part i (from 0) of :func:`precompile_parts` into n parts.
    """
    from dualarm.base import jit

    out = sys.stdout if stream is None else stream
    if not jit.JIT_ENABLED:
        print("dualarm: the JIT is off (DUALARM_NO_JIT=1 or no numba): nothing to compile",
              file=out)  # fmt: skip
        return 0.0
    from dualarm.base.cold_start import silenced

    t_all = time.perf_counter()
    with silenced():  # the progress bar says what is compiled
        steps = missing_steps(precompile_steps())
        if part is not None:
            steps = precompile_parts(steps, part[1])[part[0]]
        if not steps:
            print(f"dualarm: every entry point is compiled already ({jit.CACHE_DIR})", file=out,
                  flush=True)  # fmt: skip
            return time.perf_counter() - t_all
        print(f"dualarm: compiling into {jit.CACHE_DIR}", file=out, flush=True)
        for i, step in enumerate(steps):
            print(f"\r{_bar(i, len(steps))} {step.what} ...", end="", file=out, flush=True)
            t0 = time.perf_counter()
            step.call()
            print(f"\r{_bar(i + 1, len(steps))} {step.what}: {time.perf_counter() - t0:.1f} s",
                  file=out, flush=True)  # fmt: skip
            if i + 1 == len(steps) or steps[i + 1].group != step.group:
                marker = _done_marker(step.group)
                marker.parent.mkdir(parents=True, exist_ok=True)
                marker.touch()
    total = time.perf_counter() - t_all
    print(f"dualarm: every entry point compiled in {total:.0f} s", file=out, flush=True)
    return total


def precompile_jobs(jobs: int, stream=None) -> float:
    """:func:`precompile` in ``jobs`` processes at once (``python -m dualarm precompile --part
    i/jobs``), each compiling whole groups that the others do not; prints each process's report
    when it ends and returns the seconds it took. Nothing is started when every group is done.
    """
    jobs = _validate.integer(jobs, "jobs", lo=1, hi=64)
    out = sys.stdout if stream is None else stream
    t0 = time.perf_counter()
    missing = missing_steps()
    if not missing:
        print("dualarm: every entry point is compiled already", file=out, flush=True)
        return time.perf_counter() - t0
    parts = [p for p in range(jobs) if precompile_parts(missing, jobs)[p]]
    procs = [
        subprocess.Popen([sys.executable, "-m", "dualarm", "precompile", "--part", f"{p}/{jobs}"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        for p in parts
    ]  # fmt: skip
    failed = []
    for p, proc in zip(parts, procs, strict=True):
        report, _ = proc.communicate()
        for line in report.replace("\r", "\n").splitlines():
            if line.strip() and not line.endswith("..."):
                print(f"[part {p + 1}/{jobs}] {line}", file=out, flush=True)
        if proc.returncode != 0:
            failed.append(p + 1)
    if failed:
        raise RuntimeError(f"python -m dualarm precompile: part(s) {failed} of {jobs} failed")
    total = time.perf_counter() - t0
    print(f"dualarm: every entry point compiled in {total:.0f} s ({len(procs)} processes)",
          file=out, flush=True)  # fmt: skip
    return total


def _part(text: str) -> tuple[int, int]:
    """``"I/N"`` (I from 0) as (I, N), for ``--part``."""
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--part must be I/N, got {text!r}") from None
    if not (n >= 1 and 0 <= i < n):
        raise argparse.ArgumentTypeError(f"--part I/N needs 0 <= I < N, got {text!r}")
    return i, n


def _check_argv(argv) -> list[str]:
    """``argv``, checked to be a list of strings (``None`` would read ``sys.argv``)."""
    _validate.instance(argv, "argv", (list, tuple))
    for a in argv:
        _validate.instance(a, "argv entry", str)
    return list(argv)


def precompile_command(argv: list[str]) -> int:
    """``python -m dualarm precompile``: :func:`precompile`."""
    argv = _check_argv(argv)
    parser = argparse.ArgumentParser(
        prog="python -m dualarm precompile", description="compile every entry point the book uses"
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="processes compiling at once, each whole groups (default 1)",
    )
    parser.add_argument(
        "--part",
        type=_part,
        default=None,
        help="I/N: only part I (from 0) of the groups split N ways",
    )
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {args.jobs}")
    if args.jobs > 1 and args.part is None:
        precompile_jobs(args.jobs)
    else:
        precompile(part=args.part)
    return 0


def progress_line(desc: str, stream=None, enabled: bool = True):
    """A ``progress(done, total)`` callback that rewrites one line ("desc: done/total runs,
    elapsed s") on ``stream`` (default stderr), and a function that ends the line; both do
    nothing when ``enabled`` is False. Notebooks use :func:`dualarm.views.progress.progress_bar`
    instead."""
    _validate.instance(desc, "desc", str)
    if stream is not None and not callable(getattr(stream, "write", None)):
        raise TypeError(f"stream must be a text stream (with write) or None, got {stream!r:.40}")
    stream = sys.stderr if stream is None else stream
    t0 = time.perf_counter()

    def progress(done: int, total: int) -> None:
        if enabled:
            elapsed = time.perf_counter() - t0
            stream.write(f"\r{desc}: {done}/{total} runs, {elapsed:.0f} s")
            stream.flush()

    def close() -> None:
        if enabled:
            stream.write("\n")

    return progress, close


def montecarlo_command(argv: list[str]) -> int:
    """``python -m dualarm montecarlo``: the reaching-time grid and the Monte Carlo study."""
    argv = _check_argv(argv)
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from dualarm.studies.montecarlo import (
        FULL_STUDIES,
        QUICK_STUDIES,
        monte_carlo,
        reaching_time_grid,
    )

    parser = argparse.ArgumentParser(
        prog="python -m dualarm montecarlo",
        description="reaching-time grid and Monte Carlo study of the book",
    )
    parser.add_argument(
        "--quick", action="store_true", help="the short variant the tests use (12 runs of 1.5 s)"
    )
    parser.add_argument("--runs", type=int, default=None, help="Monte Carlo runs (default 500)")
    parser.add_argument(
        "--workers", type=int, default=0, help="worker processes (default 0: this process)"
    )
    parser.add_argument("--quiet", action="store_true", help="no progress line")
    args = parser.parse_args(argv)
    sizes = QUICK_STUDIES if args.quick else FULL_STUDIES
    runs = sizes.mc_runs if args.runs is None else args.runs

    t0 = time.perf_counter()
    grid = reaching_time_grid(sizes.grid_lam_R, sizes.grid_eps, t_final=sizes.grid_t_final)
    print(f"reaching time over lambda_min(R) x eps ({time.perf_counter() - t0:.1f} s):")
    print("  lam_R    eps   t_reach (s)   t_max (s)")
    for i, lam in enumerate(grid.lam_R):
        for j, e in enumerate(grid.eps):
            print(f"  {lam:6g} {e:6g}   {grid.t_reach[i, j]:10.4f}  {grid.t_max[i, j]:10.4f}")
    print(f"  all below t_max: {grid.all_below_bound}")

    t0 = time.perf_counter()
    progress, close = progress_line("Monte Carlo", enabled=not args.quiet)
    study = dict(n_runs=runs, t_final=sizes.mc_t_final, progress=progress)
    if args.workers > 0:
        spawn = multiprocessing.get_context("spawn")  # fork is unsafe with numba's threads
        with ProcessPoolExecutor(args.workers, mp_context=spawn) as pool:
            mc = monte_carlo(executor=pool, **study)
    else:
        mc = monte_carlo(**study)
    close()
    print(
        f"Monte Carlo, {mc.n_runs} runs of {mc.t_final:g} s ({time.perf_counter() - t0:.1f} s): "
        f"{100 * mc.fraction_within:.1f} % keep |e_x| <= {1e3 * mc.precision[0]:.3g} mm and "
        f"|e_theta| <= {1e3 * mc.precision[1]:.3g} mrad after {mc.t_after:g} s; "
        f"{mc.n_failed} stopped early"
    )
    print(
        f"  worst case: run {mc.worst_index}, ratio {mc.worst_ratio:.3f} of the precision; "
        f"max |e_x| = {1e3 * mc.worst_error[0]:.3f} mm, max |e_theta| = "
        f"{1e3 * mc.worst_error[1]:.3f} mrad; its beta = {np.round(mc.beta[mc.worst_index], 3)}"
    )
    return 0


#: The commands of ``python -m dualarm``: name -> (function of the remaining arguments, help).
COMMANDS: dict[str, tuple[Callable[[list[str]], int], str]] = {
    "precompile": (precompile_command, "compile every entry point the book uses"),
    "montecarlo": (montecarlo_command, "the reaching-time grid and the Monte Carlo study"),
}


def main(argv: list[str] | None = None) -> int:
    """Run ``python -m dualarm COMMAND [options]``; returns the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    usage = "usage: python -m dualarm COMMAND [options]\n\ncommands:\n" + "".join(
        f"  {name:12s} {text}\n" for name, (_, text) in COMMANDS.items()
    )
    if not argv or argv[0] in ("-h", "--help"):
        print(usage, end="")
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"unknown command {name!r}\n\n{usage}", end="", file=sys.stderr)
        return 2
    return COMMANDS[name][0](rest)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
