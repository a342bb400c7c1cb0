"""Shared fixtures for the book tests: the built HTML book, a local web server, headless
Chromium and its pages that may not leave 127.0.0.1, and JupyterLab started as the README says.

The book build (``jupyter-book build . -W -n --keep-going``) is the slowest step of the suite and
needs only one core, so when a selected test asks for ``book_build`` the build starts in a
subprocess as soon as the session starts, and the unit tests and the chapter notebooks run
meanwhile on the other core. Nothing is shared: the build executes every chapter itself.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILD_TIMEOUT = 3600.0  # seconds for the whole book build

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
]


def build_command(output: Path) -> list[str]:
    """The build the README documents, with the output redirected to ``output``."""
    exe = Path(sys.executable).with_name("jupyter-book")
    jb = str(exe) if exe.exists() else (shutil.which("jupyter-book") or "jupyter-book")
    return [jb, "build", str(ROOT), "-W", "-n", "--keep-going", "--path-output", str(output)]


@dataclass
class BookBuild:
    returncode: int
    log: str
    html: Path
    seconds: float

    @property
    def warnings(self) -> list[str]:
        return [line for line in self.log.splitlines() if "WARNING" in line or "ERROR" in line]


class _Build:
    """``jupyter-book build`` running in the background."""

    def __init__(self, output: Path) -> None:
        self.output = output
        self.logfile = output / "build.log"
        self.t0 = time.monotonic()
        with open(self.logfile, "w") as log:
            self.proc = subprocess.Popen(
                build_command(output), cwd=ROOT, stdout=log, stderr=subprocess.STDOUT
            )
        self._result: BookBuild | None = None

    def result(self) -> BookBuild:
        if self._result is None:
            try:
                rc = self.proc.wait(timeout=max(1.0, BUILD_TIMEOUT - self.elapsed()))
            except subprocess.TimeoutExpired:
                self.stop()
                rc = -1
            log = self.logfile.read_text(errors="replace")
            self._result = BookBuild(rc, log, self.output / "_build" / "html", self.elapsed())
        return self._result

    def elapsed(self) -> float:
        return time.monotonic() - self.t0

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            with contextlib.suppress(subprocess.TimeoutExpired):
                self.proc.wait(timeout=30)
            if self.proc.poll() is None:
                self.proc.kill()


_BUILD_KEY = pytest.StashKey["_Build | None"]()


def _needs_build(item) -> bool:
    return "book_build" in getattr(item, "fixturenames", ())


def pytest_collection_modifyitems(session, config, items):
    """Run the tests that need the built book last, so that the rest runs during the build."""
    late = [i for i in items if _needs_build(i)]
    late.sort(key=lambda i: i.path.name != "test_book_build.py")  # the build's own test first
    items[:] = [i for i in items if not _needs_build(i)] + late


@pytest.fixture(scope="session", autouse=True)
def _start_book_build_early(request, tmp_path_factory):
    """Start the build at once if any selected test needs it (see the module docstring)."""
    build = None
    if any(_needs_build(item) for item in request.session.items):
        build = _Build(tmp_path_factory.mktemp("book"))
    request.config.stash[_BUILD_KEY] = build
    yield
    if build is not None:
        build.stop()


@pytest.fixture(scope="session")
def book_build(request, tmp_path_factory) -> BookBuild:
    """The result of building the book from this working tree into a temporary folder."""
    build = request.config.stash.get(_BUILD_KEY, None)
    if build is None:
        build = _Build(tmp_path_factory.mktemp("book"))
        request.config.stash[_BUILD_KEY] = build
    return build.result()


@pytest.fixture(scope="session")
def built_html(book_build) -> Path:
    """The built HTML folder; fails (not skips) when the build left no index.html."""
    index = book_build.html / "index.html"
    if not index.exists():
        pytest.fail("the book build left no index.html:\n" + book_build.log[-5000:])
    return book_build.html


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
def book_url(built_html):
    with serve(built_html) as url:
        yield url


@pytest.fixture(scope="session")
def browser():
    """Headless Debian Chromium through playwright."""
    if not Path(CHROMIUM).exists():
        pytest.fail(
            f"{CHROMIUM} not found: install Debian's chromium (apt-get install -y chromium) "
            "or set DUALARM_CHROMIUM; the browser tests never download a browser"
        )
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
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

    Every request to another host is aborted and its URL appended to ``page.outside``; so is
    every websocket the page opens (a page of the static book opens none: it has no kernel),
    or, with ``local_websockets``, every websocket to another host (JupyterLab talks to its
    kernels over websockets on 127.0.0.1). Yields the page; the context is closed afterwards.
    """
    ctx = browser.new_context(viewport=viewport or {"width": 1200, "height": 900})
    try:
        outside: list[str] = []

        def route(r):
            if urlparse(r.request.url).hostname not in ("127.0.0.1", None):
                outside.append(r.request.url)
                r.abort()
            else:
                r.continue_()

        def websocket(ws):
            if not local_websockets or urlparse(ws.url).hostname != "127.0.0.1":
                outside.append(ws.url)

        ctx.route("**/*", route)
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


@dataclass
class LabServer:
    """A running ``jupyter lab`` on 127.0.0.1: its base URL and token."""

    base: str
    token: str
    log: Path

    def get(self, path: str) -> dict | list:
        """GET ``base + path`` from the REST API, parsed."""
        req = urllib.request.Request(self.base + path, headers=self._auth())
        with urllib.request.urlopen(req, timeout=30) as r:
            return json.loads(r.read())

    def request(self, path: str, method: str) -> None:
        req = urllib.request.Request(self.base + path, method=method, headers=self._auth())
        urllib.request.urlopen(req, timeout=10).close()

    def lab_url(self, workspace: str | None = None) -> str:
        """The URL that opens JupyterLab with the token: the default workspace, or the named
        ``workspace`` (a new name starts from a fresh layout, without the tabs that earlier
        tests left open in the shared server)."""
        path = "lab" if workspace is None else f"lab/workspaces/{workspace}"
        return f"{self.base}{path}?token={self.token}"

    def stop_kernels(self) -> None:
        """Shut down every session and every kernel the server runs."""
        for session in self.get("api/sessions"):
            self.request(f"api/sessions/{session['id']}", "DELETE")
        for kernel in self.get("api/kernels"):
            self.request(f"api/kernels/{kernel['id']}", "DELETE")

    def _auth(self) -> dict:
        return {"Authorization": f"token {self.token}"}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def run_jupyterlab(tmp: Path):
    """``JUPYTER_CONFIG_PATH=.jupyter jupyter lab`` from the repository root, exactly as in the
    README, on 127.0.0.1 with a random token; the user's own configuration, settings, workspaces
    and runtime files are kept out of the way in ``tmp``. Yields a :class:`LabServer`."""
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ)
    env.update(
        JUPYTER_CONFIG_PATH=".jupyter",  # as in the README, relative to the repository root
        JUPYTER_CONFIG_DIR=str(tmp / "config"),
        JUPYTERLAB_SETTINGS_DIR=str(tmp / "settings"),
        JUPYTERLAB_WORKSPACES_DIR=str(tmp / "workspaces"),
        JUPYTER_RUNTIME_DIR=str(tmp / "runtime"),
    )
    exe = Path(sys.executable).with_name("jupyter")
    cmd = [
        str(exe) if exe.exists() else "jupyter",
        "lab",
        "--no-browser",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        f"--IdentityProvider.token={token}",
    ]
    logpath = tmp / "lab.log"
    with open(logpath, "w") as log:
        # Its own process group: the kernels it starts can be stopped with it.
        proc = subprocess.Popen(
            cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )
        lab = LabServer(f"http://127.0.0.1:{port}/", token, logpath)
        try:
            deadline = time.monotonic() + 120
            while True:
                if proc.poll() is not None:
                    pytest.fail("jupyter lab exited:\n" + logpath.read_text()[-3000:])
                try:
                    lab.get("api/status")
                    break
                except OSError:
                    if time.monotonic() > deadline:
                        pytest.fail("jupyter lab did not answer in 120 s")
                    time.sleep(0.5)
            yield lab
        finally:
            _stop_jupyterlab(proc, lab)


def _stop_jupyterlab(proc: subprocess.Popen, lab: LabServer) -> None:
    """Shut the kernels and the server down; the server's own shutdown can hang on an
    extension, so after a grace period its process group gets SIGTERM, then SIGKILL."""
    try:
        lab.stop_kernels()
        lab.request("api/shutdown", "POST")
        proc.wait(timeout=5)
    except (OSError, subprocess.TimeoutExpired):
        for sig in (signal.SIGTERM, signal.SIGKILL):
            if proc.poll() is not None:
                break
            os.killpg(proc.pid, sig)
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(timeout=5)


@pytest.fixture(scope="session")
def jupyterlab(tmp_path_factory):
    """One JupyterLab server for the session (see :func:`run_jupyterlab`)."""
    with run_jupyterlab(tmp_path_factory.mktemp("lab")) as lab:
        yield lab
