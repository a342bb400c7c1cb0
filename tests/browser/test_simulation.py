"""Browser tests of the simulation chapter's built page (book/09_simulation.md), offline.

* the recorded 3D replay is closed until opened; opened, it shows a canvas and its playback time
  advances, with no Python server;
* the static grid switches between its precomputed runs in the browser (no kernel);
* no request (http or websocket) leaves 127.0.0.1.

The page comes from the session's book build (``built_html`` and ``book_url`` in
tests/schedule.py; tests/chromium.py provides Debian's Chromium through playwright).
"""

from __future__ import annotations

import time

import pytest

from tests import ROOT

pytestmark = [pytest.mark.book, pytest.mark.browser]

CHAPTER = ROOT / "book" / "09_simulation.md"
PAGE = "book/09_simulation.html"


@pytest.fixture(scope="module")
def browser(gl_browser):
    """The replay draws with WebGL: this module's pages open in the browser with SwiftShader."""
    return gl_browser


@pytest.fixture(scope="module")
def base_url(built_html, book_url) -> str:
    """The session's book build (tests/schedule.py), served on 127.0.0.1."""
    assert (built_html / PAGE).exists(), f"the book build has no {PAGE}"
    return book_url.rstrip("/")


@pytest.fixture(scope="module")
def page(module_page, base_url):
    """The chapter page, offline (tests/browser/conftest.py), loaded once for this module's
    tests: the replay's test only watches its iframe, the grid's moves the grid's slider."""
    return module_page(PAGE)


def _play_time(frame) -> float:
    return float(frame.locator("input").first.input_value())


def test_replay_canvas_plays_offline(page):
    # closed until the reader opens it: the player draws nothing while its block is closed
    box = page.locator("details.dualarm-replay-box")
    assert box.count() == 1 and not box.evaluate("el => el.open")
    assert not page.locator("iframe.dualarm-replay").is_visible()
    box.locator("summary").click()
    box.scroll_into_view_if_needed()  # the player starts when its frame comes into view
    frame = page.frame_locator("iframe.dualarm-replay").frame_locator(
        "iframe.dualarm-replay-player"
    )
    canvas = frame.locator("canvas").first
    # the player boots once opened (a 0.9 MB page, WebGL in software): slow on a busy machine
    canvas.wait_for(state="visible", timeout=120_000)
    box = canvas.bounding_box(timeout=120_000)
    assert box and box["width"] > 200 and box["height"] > 200
    # The playback bar's time field advances on its own (the recording loops every ~8 s).
    times = [_play_time(frame)]
    for _ in range(6):
        time.sleep(0.5)
        times.append(_play_time(frame))
    steps = [b - a for a, b in zip(times, times[1:], strict=False)]
    assert sum(s > 0 for s in steps) >= 4, times
    # Closed, the block holds no player (none plays on); opened again, the player is back.
    players = page.frame_locator("iframe.dualarm-replay").locator("iframe.dualarm-replay-player")
    summary = page.locator("details.dualarm-replay-box summary")
    summary.click()
    players.first.wait_for(state="detached", timeout=10_000)
    summary.click()
    players.first.wait_for(state="attached", timeout=10_000)
    summary.click()
    players.first.wait_for(state="detached", timeout=10_000)
    assert page.outside == []


def _grid_message(grid) -> str:
    """The status line of the panel shown."""
    shown = grid.locator(".dualarm-status-line").filter(visible=True)
    return " ".join(t for t in shown.all_inner_texts() if t.strip())


def test_static_grid_switches_without_kernel(page):
    grid = page.locator(".dualarm-static-grid").first
    grid.wait_for(state="visible", timeout=30_000)
    first = _grid_message(grid)
    assert first.startswith("✓ ok: the paper's R_f"), first  # K_f = 0.02 shown first
    img = grid.locator("img.widget-image")
    src0 = img.first.get_attribute("src")
    handle = grid.locator(".noUi-handle").first
    handle.focus()
    for _ in range(2):  # K_f: 0.02 -> 0.045 -> 0.05 (diverges)
        page.keyboard.press("ArrowRight")
    page.wait_for_function(
        "el => el.innerText.includes('DIVERGED')", arg=grid.element_handle(), timeout=10_000
    )
    assert "force loop diverged" in _grid_message(grid)
    assert img.first.get_attribute("src") != src0
    assert page.outside == []
