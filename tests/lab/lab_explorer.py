"""Drive the gain explorer of chapter 9 in JupyterLab and measure a slider release.

A JupyterLab server is started as the README says (tests/lab/server.py ``run_jupyterlab``), with
a headless Chromium of its own, so that this can run in a thread of its own while the other
tests go on (``lab_release`` in tests/lab/conftest.py). Chromium opens JupyterLab in a
workspace of its own, opens book/09_simulation.md as a notebook, runs it down to the
explorer's cell, then moves the explorer's K_p slider with the keyboard, one step up and down
seven times (each a release: the sliders have ``continuous_update=False``), and each time waits
for the new run's first curves on the page (the live dashboard draws a run as its slices
arrive), then until the run is complete and the status line has changed.
What it saw is returned for tests/lab/test_explorer.py to assert.
"""

from __future__ import annotations

import contextlib
import os
import re
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

from tests import ROOT
from tests.chromium import CHROMIUM, CPU_DRAWING_ARGS
from tests.lab.server import open_chapter, run_jupyterlab

CHAPTER = "09_simulation.md"
#: Seconds the releases wait for the machine to be quiet (tests/lab/conftest.py ``QUIET``).
QUIET_WAIT = 3600.0
#: The releases: K_p one step up and down, ending one step above the paper's value. The first
#: also pays what only a first release costs (the run's thread started, the page's first redraw
#: of the charts with new data): it is printed, and the median asserted is of the others.
RELEASE_KEYS = ("ArrowRight", "ArrowLeft", "ArrowRight", "ArrowLeft", "ArrowRight", "ArrowLeft",
                "ArrowRight")  # fmt: skip

# The dashboard: drawn by uPlot in the browser (its revision counts the runs shown), or a PNG.
_VIEW = (
    "(document.querySelector('.dualarm-explorer .dualarm-live-dashboard') || "
    "document.querySelector('.dualarm-explorer img'))"
)
_STATE = (
    """
() => {
  const ex = document.querySelector('.dualarm-explorer');
  if (!ex) return null;
  const view = """
    + _VIEW
    + """;
  const st = ex.querySelector('.dualarm-status .widget-html-content');
  const src = !view ? null : view.tagName === 'IMG' ? view.getAttribute('src')
    : view.dataset.revision ? 'revision ' + view.dataset.revision : null;
  // a run still growing on the page (the live dashboard) says data-complete="false"
  const growing = !!view && view.tagName !== 'IMG' && view.dataset.complete === 'false';
  return {src, growing, status: st ? st.innerText : '',
          canvases: ex.querySelectorAll('canvas').length};
}
"""
)

# The times the live dashboard stamps (views/live_dashboard.js), from the key press's event, ms;
# null unless the run was drawn.
_PAGE_TIMES = (
    "() => { const v = "
    + _VIEW
    + """; const k = window.__dualarmKeyT, d = v && v.dataset;
  if (!d || !d.firstDrawn || !d.firstFrame || !d.completeDrawn) return null;
  return {first: d.firstDrawn - k, frame: d.firstFrame - k, complete: d.completeDrawn - k}; }"""
)


@dataclass
class Release:
    """What one slider release did in JupyterLab."""

    opened_s: float  # chapter opened and run down to the explorer
    # per release (RELEASE_KEYS), s, on the test's clock (a round trip to the browser included):
    first_curve_s: list  # key press to the first curves of the new run on the page
    latency_s: list  # key press to the new run complete on the page (the redrawn dashboard)
    # per release, on the page's clock, from the key press's event: to the first curves of the
    # new run painted into the charts' canvases, to the frame that shows them, to the complete
    # run painted
    page_first_curve_s: list
    page_first_frame_s: list
    page_complete_s: list
    kernel_s: str  # the kernel's own share (simulation and redraw), from the status line
    load: float  # the machine's load average (1 min), the higher of before and after the releases
    before: dict  # {src, status} of the explorer before the release
    after: dict
    same_image: bool  # the same dashboard element (uPlot charts or <img>), redrawn in place
    readout: str  # the K_p slider's readout afterwards
    outside: list  # requests and websockets to other hosts
    # book/09_simulation.md has the same bytes afterwards (None until the server has stopped)
    chapter_unchanged: bool | None = None


def release_slider(tmp: Path, quiet: threading.Event | None = None) -> Release:
    """Start JupyterLab, open the chapter, release the K_p slider seven times; the measurements.

    With ``quiet``, the releases wait until it is set (at most :data:`QUIET_WAIT` s): the
    chapter is opened and run down to the explorer before, while the other tests go on, and
    only the releases are timed on the quiet machine. The page draws on the CPU
    (:data:`tests.chromium.CPU_DRAWING`): so drawn, the open JupyterLab page is idle while it
    waits.
    """
    from playwright.sync_api import sync_playwright

    chapter = ROOT / "book" / CHAPTER
    text = chapter.read_bytes()
    with run_jupyterlab(tmp) as lab, sync_playwright() as p:
        t_start = time.monotonic()
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CPU_DRAWING_ARGS)
        try:
            with open_chapter(browser, lab, CHAPTER, workspace="explorer") as page:
                release = _release(page, t_start, quiet)
        finally:
            browser.close()
            with contextlib.suppress(OSError):
                lab.stop_kernels()
    return replace(release, chapter_unchanged=chapter.read_bytes() == text)


def _release(page, t_start: float, quiet: threading.Event | None) -> Release:
    panel = page.locator(".jp-NotebookPanel").filter(has=page.locator(".jp-Cell"))
    panel.first.wait_for(state="visible", timeout=120_000)
    # Wait for the kernel; select the explorer's cell; Run > Run All Above Selected Cell,
    # then run the cell itself (the precomputed grids below it are not needed here).
    page.wait_for_selector(".jp-Notebook-ExecutionIndicator[data-status='idle']", timeout=120_000)
    cell = page.locator(".jp-CodeCell").filter(has_text="explorer = gain_explorer").first
    cell.scroll_into_view_if_needed(timeout=60_000)
    cell.locator(".jp-InputPrompt").first.click()
    page.get_by_text("Run", exact=True).first.click()
    page.get_by_text("Run All Above Selected Cell", exact=True).first.click()
    cell.locator(".jp-InputPrompt").first.click()
    page.keyboard.press("Control+Enter")  # run the selected cell
    page.wait_for_function(
        f"() => {{ const s = ({_STATE})(); return s && s.src && s.status.includes('t_max'); }}",
        timeout=300_000,
    )
    # Every cell done (no "[*]" prompt left, the kernel idle): a release is then served at once.
    page.wait_for_function(
        "() => document.querySelector(\".jp-Notebook-ExecutionIndicator[data-status='idle']\")"
        " && ![...document.querySelectorAll('.jp-InputPrompt')]"
        ".some(p => p.innerText.includes('*'))",
        timeout=300_000,
    )
    opened = time.monotonic() - t_start
    before = page.evaluate(_STATE)
    page.evaluate(f"() => {{ {_VIEW}.dataset.mark = '1'; }}")
    # the key press's own time on the page's clock (performance.now), seen before any handler
    page.evaluate(
        "() => document.addEventListener('keydown', e => { window.__dualarmKeyT = e.timeStamp; },"
        " true)"
    )
    slider = page.locator(".dualarm-explorer .widget-slider").filter(has_text="K_p")
    handle = slider.first.locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    handle.focus()
    if quiet is not None:
        quiet.wait(QUIET_WAIT)
    first, latency, page_first, page_frame, page_complete = [], [], [], [], []
    load = os.getloadavg()[0]
    state = before
    for key in RELEASE_KEYS:  # K_p: 15 -> 15.5 -> 15 -> ... -> 15.5, each sent on release
        t0 = time.monotonic()
        page.keyboard.press(key)
        # polled at every animation frame: the first frame that shows the new run
        page.wait_for_function(
            "(old) => { const s = (" + _STATE + ")(); return s && s.src !== old.src; }",
            arg=state,
            timeout=120_000,
        )
        first.append(time.monotonic() - t0)
        page.wait_for_function(
            "(old) => { const s = (" + _STATE + ")(); "
            "return s && s.src !== old.src && !s.growing && !s.status.includes('simulating'); }",
            arg=state,
            timeout=120_000,
        )
        latency.append(time.monotonic() - t0)
        drawn = page.evaluate(_PAGE_TIMES)
        if drawn is not None:
            page_first.append(drawn["first"] / 1e3)
            page_frame.append(drawn["frame"] / 1e3)
            page_complete.append(drawn["complete"] / 1e3)
        state = page.evaluate(_STATE)
    after = state
    load = max(load, os.getloadavg()[0])
    kernel = re.search(r"\(([0-9.]+) s\)\s*$", after["status"])
    same = page.evaluate(f"() => {_VIEW}.dataset.mark")
    return Release(
        opened_s=opened,
        first_curve_s=first,
        latency_s=latency,
        page_first_curve_s=page_first,
        page_first_frame_s=page_frame,
        page_complete_s=page_complete,
        kernel_s=kernel.group(1) if kernel else "?",
        load=load,
        before=before,
        after=after,
        same_image=same == "1",
        readout=slider.first.locator(".widget-readout").inner_text().strip(),
        outside=list(page.outside),
    )
