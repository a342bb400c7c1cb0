"""Live: the gain explorer re-simulates in JupyterLab when a slider is released.

The server is the session's ``jupyterlab`` fixture (tests/conftest.py): JupyterLab started as
the README says (``JUPYTER_CONFIG_PATH=.jupyter jupyter lab``) on 127.0.0.1 with a token, the
user's own settings kept out of the way. Headless Chromium opens JupyterLab in a workspace of
its own (no tabs left by earlier tests), opens book/08_simulation.md as a notebook, runs it
down to the explorer's cell, then moves the explorer's K_p slider with the keyboard (a release:
the sliders have ``continuous_update=False``) and waits until the status line and the dashboard
image change. The dashboard is redrawn in place: the same ``<img>`` element gets the new
picture. The time from the key press to the new image, and the kernel's own share of it (the
status line's seconds: simulation and redraw), are printed (``-s`` shows them); the ceiling
asserted is generous, since the machine is shared. No request and no websocket leaves
127.0.0.1; the kernels are shut down afterwards.
"""

from __future__ import annotations

import contextlib
import re
import time

import pytest

CHAPTER = "08_simulation.md"

pytestmark = [pytest.mark.browser, pytest.mark.timeout(900)]


_STATE = """
() => {
  const ex = document.querySelector('.dualarm-explorer');
  if (!ex) return null;
  const img = ex.querySelector('img');
  const st = ex.querySelector('.widget-html-content');
  return {src: img ? img.getAttribute('src') : null, status: st ? st.innerText : ''};
}
"""


def test_slider_release_resimulates(jupyterlab, offline_page):
    t_start = time.monotonic()
    try:
        with offline_page(
            jupyterlab.lab_url(workspace="explorer"),
            viewport={"width": 1400, "height": 1000},
            wait_until="domcontentloaded",
            timeout=120_000,
            local_websockets=True,
        ) as page:
            _run_explorer(page, t_start)
    finally:
        with contextlib.suppress(OSError):
            jupyterlab.stop_kernels()


def _run_explorer(page, t_start: float) -> None:
    listing = page.locator(".jp-DirListing-content")
    listing.get_by_text("book", exact=True).dblclick(timeout=120_000)
    listing.get_by_text(CHAPTER, exact=True).dblclick(timeout=60_000)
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
    t_ran = time.monotonic() - t_start
    before = page.evaluate(_STATE)
    assert before["status"].startswith("✓ ok: completed"), before
    page.evaluate("() => { document.querySelector('.dualarm-explorer img').dataset.mark = '1'; }")
    slider = page.locator(".dualarm-explorer .widget-slider").filter(has_text="K_p")
    handle = slider.first.locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    handle.focus()
    t0 = time.monotonic()
    page.keyboard.press("ArrowRight")  # K_p: 15 -> 15.5, sent on release
    page.wait_for_function(
        "(old) => { const s = (" + _STATE + ")(); "
        "return s && s.src !== old.src && !s.status.includes('simulating'); }",
        arg=before,
        timeout=120_000,
    )
    latency = time.monotonic() - t0
    after = page.evaluate(_STATE)
    kernel = re.search(r"\(([0-9.]+) s\)\s*$", after["status"])
    print(
        f"\nchapter opened and run down to the explorer in {t_ran:.1f} s; "
        f"slider release -> redrawn dashboard in JupyterLab: {latency:.2f} s "
        f"(in the kernel: {kernel.group(1) if kernel else '?'} s)"
    )
    same = page.evaluate("() => document.querySelector('.dualarm-explorer img').dataset.mark")
    assert same == "1"  # the same element, redrawn in place
    assert after["status"] != before["status"] or after["src"] != before["src"]
    assert after["status"].startswith("✓ ok: completed")
    assert slider.first.locator(".widget-readout").inner_text().strip() == "15.5"
    assert latency < 60.0
    assert page.outside == []
