"""Tests of the browser kernels' worker (:mod:`dualarm.views.browser_worker`): its script, on a
page opened from ``file://`` in headless Chromium, runs the closed loop in a Web Worker as
:func:`dualarm.simulate` does, a newer run supersedes an older one, and the ES modules inline
into one classic script."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import dualarm
from dualarm.sim.loop import start_run
from dualarm.sim.result import ROW_LAYOUT
from dualarm.views import browser_kernel as bk
from dualarm.views import browser_worker as bw

RTOL = 1e-9


def _page(tmp_path, copies: int = 2) -> str:
    """A page that includes the worker's script ``copies`` times (as two explorers would)."""
    path = tmp_path / "worker.html"
    script = bw.worker_script_html()
    path.write_text('<!doctype html><meta charset="utf-8"><title>worker</title>' + script * copies)
    return path.as_uri()


def _largest_difference(py: np.ndarray, js: np.ndarray) -> float:
    worst, start = 0.0, 0
    for name, width in ROW_LAYOUT:
        if name != "constraint_residual":
            for c in range(start, start + width):
                peak = np.abs(py[:, c]).max()
                diff = np.abs(js[:, c] - py[:, c]).max()
                worst = max(worst, diff / peak if peak > 0 else diff)
        start += width
    return worst


_RUN = """async ([input, shorter]) => {
  const K = window.dualarmKernels;
  await K.ready;
  const vsc = K.client("vsc");
  const first = vsc.run(shorter);   // in flight when the next run comes
  const second = vsc.run(shorter);  // waits, then is superseded by the third
  const third = vsc.run(input);
  const [a, b, c] = await Promise.all([first, second, third]);
  return { first: a, second: b, rows: Array.from(c.out.subarray(0, c.rows * c.width)),
           status: c.status, width: c.width, ms: c.ms, kinds: K.kinds,
           scripts: document.querySelectorAll("script.dualarm-kernels").length };
}"""


def test_worker_runs_the_closed_loop_from_a_file_page(offline_page, tmp_path):
    """From file://, two copies of the script on the page: the worker's run of "vsc" equals
    the compiled loop to 1e-9 of each signal's peak with the same stop code, and the two runs
    a newer one superseded resolve null."""
    # off its path at the start: a reaching phase, so that the run is not a trivial one
    scenario = replace(dualarm.paper_scenario(), initial_error=(0.02, -0.05))
    inp, shorter = bk.kernel_input(scenario, 1.0), bk.kernel_input(scenario, 0.2)
    run = start_run(scenario, 1.0)
    run.run()
    py = run.out[: run.rows]
    with offline_page(_page(tmp_path)) as page:
        got = page.evaluate(_RUN, [inp, shorter])
        assert page.outside == []
    assert got["first"] is None and got["second"] is None
    assert got["scripts"] == 2 and set(got["kinds"]) == set(bw.WORKER_KERNELS)
    rows = np.asarray(got["rows"]).reshape(-1, got["width"])
    assert got["status"] == int(run.status)
    assert rows.shape == py.shape
    assert _largest_difference(py, rows) <= RTOL
    print(f"worker run of 1 s: {got['ms']:.1f} ms")


def test_worker_rejects_a_kernel_error(offline_page, tmp_path):
    """A kernel that throws rejects its promise with the kernel's message."""
    inp = bk.kernel_input(dualarm.paper_scenario(), 0.01)
    inp["ctrl"]["code"] = 99
    with offline_page(_page(tmp_path, copies=1)) as page:
        msg = page.evaluate(
            "async (i) => { try { await window.dualarmKernels.client('vsc').run(i); return ''; }"
            " catch (e) { return e.message; } }",
            inp,
        )
    assert "no law with code 99" in msg


def test_worker_source_inlines_the_modules_once():
    """Each module once, no module statement left, and a module that imports one not listed
    before it is refused."""
    src = bw.worker_source()
    for kernel in bw.WORKER_KERNELS.values():
        for path in kernel.modules:
            assert src.count(f'M["{path.name}"] = ') == 1
    assert "\nimport " not in src and "\nexport " not in src
    with pytest.raises(ValueError, match="not listed before it"):
        bw.worker_source({"vsc": bw.WorkerKernel((bk.KERNEL_MODULE,), "simulate", dict)})
