"""pytest plugin (declared in the root conftest.py): headless Chromium for every folder that
needs it (the browser tests, the JupyterLab tests, the PDF sample, the 3D viewer's unit test),
its pages that may not leave 127.0.0.1, and a local web server."""

from __future__ import annotations

import contextlib
import functools
import http.server
import os
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

# Debian's chromium, driven by pip's playwright (never `playwright install`).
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
    # No host name resolves but 127.0.0.1's: a request to another host fails at once, and
    # record_outside() lists it. (The pages are guarded by listening, not by routing: with a
    # route, playwright turns the context's HTTP cache off, and every page load then fetched and
    # compiled the same scripts, MathJax and the widget manager, again.)
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
]
#: With these, Chromium draws its 2D canvases and composites its pages on the CPU. This machine
#: has no GPU, and SwiftShader GL, its emulation in software, costs more CPU than the CPU
#: rasteriser: visits of the four pages with charts took 54 CPU-s instead of 83. A page that
#: runs WebGL (viser's 3D viewer) is the exception: WebGL runs on SwiftShader in either browser,
#: and composited on the CPU its every frame is read back from the emulated GPU (chapter 09's
#: replay test: 31 CPU-s instead of 21), so those pages open in :func:`gl_browser`.
CPU_DRAWING = ("--disable-accelerated-2d-canvas", "--disable-gpu-compositing")
#: The suite's arguments with :data:`CPU_DRAWING`: the browsers of pages without WebGL.
CPU_DRAWING_ARGS = [*CHROMIUM_ARGS, *CPU_DRAWING]


def record_outside(context) -> list[str]:
    """The list to which every request of ``context`` to a host other than 127.0.0.1 (http,
    https) is appended from now on (such a request fails: see :data:`CHROMIUM_ARGS`)."""
    outside: list[str] = []

    def request(r) -> None:
        url = urlparse(r.url)
        if url.scheme in ("http", "https") and url.hostname != "127.0.0.1":
            outside.append(r.url)

    context.on("request", request)
    return outside


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:
        pass


@contextlib.contextmanager
def serve(directory: Path):
    """Serve ``directory`` on 127.0.0.1 at a free port; yields the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture(scope="session")
def chromium_type():
    """playwright's Chromium launcher, started once for the session; it launches Debian's
    Chromium (:data:`CHROMIUM`), never a downloaded one."""
    if not Path(CHROMIUM).exists():
        pytest.fail(
            f"{CHROMIUM} not found: install Debian's chromium (apt-get install -y chromium) "
            "or set DUALARM_CHROMIUM; the browser tests never download a browser"
        )
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        yield p.chromium


@pytest.fixture(scope="session")
def browser(chromium_type):
    """The session's headless Chromium for every page without WebGL: it draws on the CPU
    (:data:`CPU_DRAWING`)."""
    b = chromium_type.launch(executable_path=CHROMIUM, args=CPU_DRAWING_ARGS)
    try:
        yield b
    finally:
        b.close()


@pytest.fixture(scope="session")
def gl_browser(chromium_type):
    """Headless Chromium that composites on SwiftShader GL, for the pages that run WebGL
    (viser's 3D viewer; see :data:`CPU_DRAWING`); the others open in :func:`browser`."""
    b = chromium_type.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
    try:
        yield b
    finally:
        b.close()


@contextlib.contextmanager
def open_offline_page(
    browser,
    url: str,
    *,
    viewport: dict | None = None,
    wait_until: str = "load",
    timeout: float | None = None,
    local_websockets: bool = False,
):
    """A new browser context and page at ``url`` that may not leave 127.0.0.1.

    Every request to another host fails and its URL is appended to ``page.outside``; so is
    every websocket the page opens (a page of the static book opens none: it has no kernel),
    or, with ``local_websockets``, every websocket to another host (JupyterLab talks to its
    kernels over websockets on 127.0.0.1). Yields the page; the context is closed afterwards.
    """
    ctx = browser.new_context(viewport=viewport or {"width": 1200, "height": 900})
    try:
        outside = record_outside(ctx)

        def websocket(ws):
            if not local_websockets or urlparse(ws.url).hostname != "127.0.0.1":
                outside.append(ws.url)

        page = ctx.new_page()
        page.on("websocket", websocket)
        page.outside = outside  # type: ignore[attr-defined]
        page.goto(url, wait_until=wait_until, timeout=timeout)
        yield page
    finally:
        ctx.close()


@pytest.fixture(scope="session")
def offline_page(browser):
    """``with offline_page(url, ...) as page``: :func:`open_offline_page` in the session's
    browser."""
    return functools.partial(open_offline_page, browser)
