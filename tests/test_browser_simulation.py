"""Browser tests of the simulation chapter's built page (book/07_simulation.md), offline.

* the recorded 3D replay shows a canvas and its playback time advances, with no Python server;
* the static grid switches between its precomputed runs in the browser (no kernel);
* no request (http or websocket) leaves 127.0.0.1.

The page comes from ``DUALARM_BOOK_HTML`` (a built ``_build/html``), else from the repository's
``_build/html`` when it is newer than the chapter and the modules it shows, else the chapter is
built alone with ``jupyter-book -W`` into a temporary folder. Chromium is Debian's
``/usr/bin/chromium`` driven by pip playwright (never ``playwright install``).
"""

from __future__ import annotations

import functools
import http.server
import os
import shutil
import subprocess
import threading
import time
from pathlib import Path
from urllib.parse import urlparse

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
CHAPTER = ROOT / "book" / "07_simulation.md"
PAGE = "book/07_simulation.html"
SOURCES = [CHAPTER, ROOT / "src/dualarm/scene3d.py", ROOT / "src/dualarm/widgets.py"]
CHROMIUM = os.environ.get("DUALARM_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _fresh(html_root: Path) -> bool:
    page = html_root / PAGE
    if not page.exists():
        return False
    return page.stat().st_mtime >= max(p.stat().st_mtime for p in SOURCES)


@pytest.fixture(scope="module")
def html_root(tmp_path_factory) -> Path:
    env = os.environ.get("DUALARM_BOOK_HTML")
    if env:
        root = Path(env)
        assert (root / PAGE).exists(), f"DUALARM_BOOK_HTML={env} has no {PAGE}"
        return root
    if _fresh(ROOT / "_build" / "html"):
        return ROOT / "_build" / "html"
    if shutil.which("jupyter-book") is None:
        pytest.fail("jupyter-book is not installed and no built page is available")
    out = tmp_path_factory.mktemp("book07")
    toc = out / "_toc.yml"
    toc.write_text("format: jb-book\nroot: book/07_simulation\n", encoding="utf-8")
    cmd = ["jupyter-book", "build", str(ROOT), "--toc", str(toc), "--path-output", str(out)]
    proc = subprocess.run(
        [*cmd, "-W", "-n", "--keep-going"], capture_output=True, text=True, timeout=900
    )
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    return out / "_build" / "html"


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:
        pass


@pytest.fixture(scope="module")
def base_url(html_root):
    handler = functools.partial(_QuietHandler, directory=str(html_root))
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=srv.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()
    srv.server_close()


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"no chromium at {CHROMIUM}")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, base_url):
    """The chapter page; requests leaving 127.0.0.1 are aborted and listed in ``page.outside``."""
    ctx = browser.new_context(viewport={"width": 1200, "height": 900})
    pg = ctx.new_page()
    outside: list[str] = []

    def route(r):
        host = urlparse(r.request.url).hostname
        if host not in ("127.0.0.1", None):
            outside.append(r.request.url)
            r.abort()
        else:
            r.continue_()

    ctx.route("**/*", route)
    pg.on("websocket", lambda ws: outside.append(ws.url))
    pg.outside = outside  # type: ignore[attr-defined]
    pg.goto(f"{base_url}/{PAGE}", wait_until="load")
    yield pg
    ctx.close()


def _play_time(frame) -> float:
    return float(frame.locator("input").first.input_value())


def test_replay_canvas_plays_offline(page):
    frame = page.frame_locator("iframe.dualarm-replay")
    canvas = frame.locator("canvas").first
    canvas.wait_for(state="visible", timeout=30_000)
    box = canvas.bounding_box()
    assert box and box["width"] > 200 and box["height"] > 200
    # The playback bar's time field advances on its own (the recording loops every ~8 s).
    times = [_play_time(frame)]
    for _ in range(6):
        time.sleep(0.5)
        times.append(_play_time(frame))
    steps = [b - a for a, b in zip(times, times[1:], strict=False)]
    assert sum(s > 0 for s in steps) >= 4, times
    assert page.outside == []


def _grid_message(grid) -> str:
    return " ".join(t for t in grid.locator(".widget-html-content").all_inner_texts() if t.strip())


def test_static_grid_switches_without_kernel(page):
    grid = page.locator(".dualarm-static-grid").first
    grid.wait_for(state="visible", timeout=30_000)
    first = _grid_message(grid)
    assert first.startswith("completed")
    img = grid.locator("img.widget-image")
    src0 = img.first.get_attribute("src")
    handle = grid.locator(".noUi-handle").first
    handle.focus()
    for _ in range(4):  # K_f: 0.005 -> 0.01 -> 0.02 -> 0.045 -> 0.05 (diverges)
        page.keyboard.press("ArrowRight")
    page.wait_for_function(
        "el => el.innerText.includes('DIVERGED')", arg=grid.element_handle(), timeout=10_000
    )
    assert "force loop diverged" in _grid_message(grid)
    assert img.first.get_attribute("src") != src0
    assert page.outside == []
