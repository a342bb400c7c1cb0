"""Live: the gain explorer re-simulates in JupyterLab when a slider is released.

tests/lab/lab_explorer.py drives it (``lab_release`` in tests/lab/conftest.py: in the background
once the book is built, when the session builds it): JupyterLab started as the README says
(``JUPYTER_CONFIG_PATH=.jupyter jupyter lab``) on 127.0.0.1 with a token, the user's own
settings kept out of the way; book/09_simulation.md opened as a notebook and run down to the
explorer; the K_p slider released seven times, one step up and down. The dashboard is drawn in
the browser by uPlot (dualarm.views.live_dashboard) and redrawn in place: the same eight charts
get the new run.
The times from the key press to the new run's first curves on the page (it streams slice by
slice) and to the run complete, and the kernel's own share (the status line's seconds:
simulation and sending the curves), are printed (``-s`` shows them); the median time to the
first curves painted, on the page's clock, is asserted. The time to the frame that shows them
is printed beside it: headless Chromium composites on the CPU (tests.chromium.CPU_DRAWING),
and on a busy machine its frames come long after the canvases are painted. No request and no
websocket leaves 127.0.0.1; the kernels are shut down afterwards; the chapter's file is not
written (autosave is off in the test's settings).
"""

from __future__ import annotations

import math
import statistics

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.timeout(900)]

#: Seconds from the key press to the first curves of the new run painted into the charts'
#: canvases, the median of the releases after the first, on the page's clock (the key's event
#: to the end of the first paint of the new run): the first slice (0.05 s of simulated time) is
#: sent as soon as it is done, and the page paints the first message of a new run at once.
#: Held while the machine is no busier than a CI run makes it (:data:`CI_LOAD`).
FIRST_CURVE_LIMIT = 0.3
#: The load average (1 min, two cores) up to which :data:`FIRST_CURVE_LIMIT` is held. On a
#: busier machine every process of the path (browser, server, kernel) waits for a core: 0.35 s
#: was measured at a load of 9.8.
CI_LOAD = 4.0
#: The ceiling on a busier machine.
BUSY_LIMIT = 1.0


def _seconds(values, digits: int) -> str:
    return ", ".join(f"{v:.{digits}f}" for v in values) + " s"


def _spread(values) -> str:
    """Median, min and max of the releases after the first, s."""
    later = values[1:]
    if not later:
        return "none"
    return f"median {statistics.median(later):.3f} s ({min(later):.3f}-{max(later):.3f})"


def test_slider_release_resimulates(quiet_machine, lab_release):
    r = lab_release
    later = r.page_first_curve_s[1:]  # the first release is printed, not in the median
    median = statistics.median(later) if later else math.inf
    limit = FIRST_CURVE_LIMIT if r.load <= CI_LOAD else BUSY_LIMIT
    print(
        f"\nchapter opened and run down to the explorer in {r.opened_s:.1f} s; "
        f"{len(r.first_curve_s)} releases of K_p (load {r.load:.1f}); on the page's "
        f"clock, from the key press's event, after the first release: to the first curves of "
        f"the new run painted {_spread(r.page_first_curve_s)}, to the frame that shows them "
        f"{_spread(r.page_first_frame_s)}, to the run complete {_spread(r.page_complete_s)}; "
        f"every release: {_seconds(r.page_first_curve_s, 3)} / "
        f"{_seconds(r.page_first_frame_s, 3)} / {_seconds(r.page_complete_s, 3)}; on the "
        f"test's clock: to the first curves {_seconds(r.first_curve_s, 3)}, to the run complete "
        f"{_seconds(r.latency_s, 2)} (in the kernel, last run: {r.kernel_s} s); the first-curve "
        f"median held to {limit} s"
    )
    # the paper's values at the start, and the line says so; after the releases, K_p is not
    assert r.before["status"].startswith("✓ ok: the paper's R_f, R_p, ε, Δ_f, Δ_p, K_f, K_p;")
    assert r.after["canvases"] == 8 and r.after["src"].startswith("revision")  # uPlot
    assert r.same_image  # the same element, redrawn in place
    assert r.after["status"] != r.before["status"] or r.after["src"] != r.before["src"]
    assert "changed: K_p = 15.5 1/s (paper: 15)" in r.after["status"], r.after
    assert ": completed;" in r.after["status"]
    assert r.readout == "15.5"
    assert all(f <= t < 60.0 for f, t in zip(r.first_curve_s, r.latency_s, strict=True))
    assert len(r.page_first_curve_s) == len(r.first_curve_s)  # every release drew a new run
    # each run's first curves painted before the frame that shows them, and not after the run
    times = zip(r.page_first_curve_s, r.page_first_frame_s, r.page_complete_s, strict=True)
    assert all(0 < f <= min(frame, c) for f, frame, c in times)
    assert median <= limit
    assert r.outside == []
    assert r.chapter_unchanged  # no save wrote to the repository's book/
