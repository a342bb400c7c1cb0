"""Live: the transfer chapter's sliders re-simulate in JupyterLab when one is released.

The session's JupyterLab server (``jupyterlab`` in tests/lab/conftest.py, started as the README
says) has book/14_wall_transfer.md open as a notebook in headless Chromium (``opened_chapter``,
which tests/lab/test_jupyterlab.py checks first); only the cell of the live explorer is run
(it imports what it needs), then its K_f slider is released once with the keyboard (the
sliders have ``continuous_update=False``). The status line must then report the
new K_f with the run's outcome, and the picture must be replaced in place. No request and no
websocket leaves 127.0.0.1; the kernels are shut down afterwards, and the chapter's file is not
written (autosave is off in the test's settings).
"""

from __future__ import annotations

import contextlib

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.timeout(900)]

_STATE = """
() => {
  const ex = document.querySelector('.dualarm-wall-live');
  if (!ex) return null;
  const img = ex.querySelector('img');
  const st = [...ex.querySelectorAll('.widget-html-content')].map(e => e.innerText).join(' ');
  return {src: img ? img.getAttribute('src') : null, status: st,
          sliders: ex.querySelectorAll('.widget-slider').length};
}
"""


def test_live_wall_explorer_resimulates_on_release(jupyterlab, opened_chapter):
    page = opened_chapter.page
    try:
        page.wait_for_selector(
            ".jp-Notebook-ExecutionIndicator[data-status='idle']", timeout=120_000
        )
        cell = page.locator(".jp-CodeCell").filter(has_text="live_wall_explorer()").first
        cell.scroll_into_view_if_needed(timeout=60_000)
        cell.locator(".jp-InputPrompt").first.click()
        page.keyboard.press("Control+Enter")  # this cell only
        page.wait_for_function(
            f"() => {{ const s = ({_STATE})(); return s && s.src && s.sliders === 6; }}",
            timeout=300_000,
        )
        before = page.evaluate(_STATE)
        assert "K_f = 0.3 1/kg" in before["status"] and "completed" in before["status"]
        assert "disabled" not in before["status"]  # a kernel is behind it here
        # the picture's widget (an <img> with alt text inside an HTML widget)
        page.evaluate("() => { document.querySelector('.dualarm-wall-live img')"
                      ".closest('.widget-html').dataset.mark = '1'; }")  # fmt: skip
        slider = page.locator(".dualarm-wall-live .widget-slider").filter(has_text="K_f")
        handle = slider.first.locator(".noUi-handle")
        handle.scroll_into_view_if_needed()
        handle.focus()
        page.keyboard.press("ArrowRight")  # one step of K_f, sent on release
        page.wait_for_function(
            "(old) => { const s = (" + _STATE + ")(); "
            "return s && s.src !== old.src && s.status !== old.status; }",
            arg=before,
            timeout=120_000,
        )
        after = page.evaluate(_STATE)
        readout = slider.first.locator(".widget-readout").inner_text().strip()
        same = page.evaluate(
            "() => document.querySelector('.dualarm-wall-live img')"
            ".closest('.widget-html').dataset.mark"
        )
        outside = list(page.outside)
    finally:
        with contextlib.suppress(OSError):
            jupyterlab.stop_kernels()
    k_f = float(readout)  # the readout keeps trailing zeros ("0.350"), the status does not
    assert k_f > 0.3 and f"K_f = {k_f:g} 1/kg" in after["status"], (readout, after)
    assert same == "1"  # the same picture widget, its image replaced in place
    assert outside == []
    assert opened_chapter.path.read_bytes() == opened_chapter.text
