"""Shared fixtures for the book tests: the built HTML book, a local web server, headless
Chromium and its pages that may not leave 127.0.0.1, and JupyterLab started as the README says.

The book build (``jupyter-book build . -W -n --keep-going``) is the slowest step of the suite and
needs only one core, so when a selected test asks for ``book_build`` the build starts in a
subprocess as soon as the session starts, and the unit tests run meanwhile on the other core.
The build executes every chapter, once: the chapters' own tests then read the build's result
(see :func:`pytest_collection_modifyitems`) rather than executing each chapter a second time.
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
        self._lock = threading.Lock()  # the jobs after the build wait for it in their thread

    def result(self) -> BookBuild:
        with self._lock:
            return self._wait()

    def _wait(self) -> BookBuild:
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


def visit_pages(html: Path) -> dict:
    """:func:`book_visits.visit_every_page` of the book in ``html``, served on 127.0.0.1."""
    from book_visits import visit_every_page

    with serve(html) as url:
        return visit_every_page(html, url)


def build_unexecuted(out: Path, edition: str) -> Path:
    """``jupyter-book build`` of this tree into ``out`` with execution off (through a copy of
    ``_config.yml``) and ``DUALARM_EDITION=edition``; returns the HTML folder."""
    import yaml

    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())
    cfg["execute"]["execute_notebooks"] = "off"
    # local extensions are found relative to the configuration file: point them at the tree
    local = cfg["sphinx"]["local_extensions"]
    cfg["sphinx"]["local_extensions"] = {k: str(ROOT / v) for k, v in local.items()}
    config = out / "_config.yml"
    config.write_text(yaml.safe_dump(cfg, sort_keys=False))
    env = dict(os.environ, DUALARM_EDITION=edition)
    cmd = [c for c in build_command(out) if c not in ("-W", "-n")] + ["--config", str(config)]
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=1100)
    html = out / "_build" / "html"
    if proc.returncode != 0 or not (html / "index.html").exists():
        pytest.fail(f"{edition} build failed ({proc.returncode}):\n{proc.stdout[-4000:]}")
    return html


def print_pdf_sample(html: Path, out: Path) -> tuple[Path, list]:
    """tools/build_pdf.py's ``print_book`` of its ``SAMPLE`` pages into ``out``."""
    build_pdf = load_build_pdf()
    return out, build_pdf.print_book(html, out, build_pdf.SAMPLE)


def load_tool(name: str):
    """``tools/<name>.py`` as a module (tools/ is not a package), loaded once."""
    import importlib.util

    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # dataclasses look their module up there
        spec.loader.exec_module(module)
    return sys.modules[name]


def load_build_pdf():
    """tools/build_pdf.py as a module."""
    return load_tool("build_pdf")


#: Slow work of the browser and book tests, by the name of the session fixture that returns
#: its result: ``job(html, tmp)``, ``html`` the built book (None for the jobs that need none,
#: :data:`NEEDS_NO_BUILD`). When the session builds the book, the jobs its tests need run one
#: after the other in a thread of their own once the build is done, while the unit tests still
#: run: they use the core that the build leaves free.
AFTER_BUILD = {
    "page_visits": lambda html, tmp: visit_pages(html),
    "student_html": lambda html, tmp: build_unexecuted(tmp, "student"),
    "pdf_sample": lambda html, tmp: print_pdf_sample(html, tmp / "sample.pdf"),
    "lab_release": lambda html, tmp: lab_release_slider(tmp),
}


def lab_release_slider(tmp: Path):
    """tests/lab_explorer.py: one slider release of the gain explorer in JupyterLab (with uPlot
    vendored first, as every book build does, so that the dashboard is drawn in the browser)."""
    from lab_explorer import release_slider

    load_tool("vendor_assets").ensure_vendored(log=lambda *_: None)
    return release_slider(tmp)


NEEDS_NO_BUILD = {"student_html", "lab_release"}


class _AfterBuild:
    """The :data:`AFTER_BUILD` jobs ``names``, started in one background thread once ``build``
    is done; :meth:`result` waits for one (and raises what it raised)."""

    def __init__(self, build: _Build, names: list[str], tmp_path_factory) -> None:
        from concurrent.futures import ThreadPoolExecutor

        self._pool = ThreadPoolExecutor(1, thread_name_prefix="after-build")
        self._futures = {
            name: self._pool.submit(self._run, build, name, tmp_path_factory.mktemp(name))
            for name in names
        }

    @staticmethod
    def _run(build: _Build, name: str, tmp: Path):
        result = build.result()
        if name in NEEDS_NO_BUILD:
            return AFTER_BUILD[name](None, tmp)
        if not (result.html / "index.html").exists():
            raise RuntimeError(f"{name}: the book build left no index.html")
        return AFTER_BUILD[name](result.html, tmp)

    def __contains__(self, name: str) -> bool:
        return name in self._futures

    def result(self, name: str):
        return self._futures[name].result()

    def stop(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


_BUILD_KEY = pytest.StashKey["_Build | None"]()
_AFTER_KEY = pytest.StashKey["_AfterBuild | None"]()


def _needs_build(item) -> bool:
    return "book_build" in getattr(item, "fixturenames", ())


def _after_build(request, name: str, html: Path | None, tmp_path_factory):
    """The result of :data:`AFTER_BUILD` job ``name`` on the built book ``html``: from the
    background thread when the session started it, else computed here."""
    jobs = request.config.stash.get(_AFTER_KEY, None)
    if jobs is not None and name in jobs:
        return jobs.result(name)
    return AFTER_BUILD[name](html, tmp_path_factory.mktemp(name))


def _uses_after_build(item) -> bool:
    """The test waits for an :data:`AFTER_BUILD` job."""
    return bool(AFTER_BUILD.keys() & set(getattr(item, "fixturenames", ())))


def _is_chapter(item) -> bool:
    """A book chapter's test (the root conftest.py's ChapterItem)."""
    return hasattr(type(item), "executed_by")


def pytest_collection_modifyitems(session, config, items):
    """Run the tests that need the built book last, so that the rest runs during the build.

    When the build runs, it executes every chapter: the chapters' tests then check the build's
    execution instead of executing the chapters a second time (see the root conftest.py).
    """
    if any(_needs_build(i) for i in items):

        def executed_by():
            result = config.stash[_BUILD_KEY].result()
            return result.log, result.html

        for item in items:
            if _is_chapter(item):
                item.executed_by = executed_by
    building = any(_needs_build(i) for i in items)
    is_late = [
        _needs_build(i)
        or (_is_chapter(i) and i.executed_by is not None)
        or (building and _uses_after_build(i))
        for i in items
    ]
    late = [i for i, flag in zip(items, is_late, strict=True) if flag]
    # the build's own test first, then the chapters, then the tests of the built pages, and
    # last those that wait for the work done after the build in the background
    late.sort(
        key=lambda i: (
            i.path.name != "test_book_build.py",
            not _is_chapter(i),
            _uses_after_build(i),
        )
    )
    items[:] = [i for i, flag in zip(items, is_late, strict=True) if not flag] + late


@pytest.fixture(scope="session", autouse=True)
def _start_book_build_early(request, tmp_path_factory):
    """Start the build at once if any selected test needs it (see the module docstring)."""
    build = jobs = None
    items = request.session.items
    if any(_needs_build(item) for item in items):
        build = _Build(tmp_path_factory.mktemp("book"))
        used = set().union(*(getattr(item, "fixturenames", ()) for item in items))
        jobs = _AfterBuild(build, [n for n in AFTER_BUILD if n in used], tmp_path_factory)
    request.config.stash[_BUILD_KEY] = build
    request.config.stash[_AFTER_KEY] = jobs
    yield
    if build is not None:
        build.stop()
        jobs.stop()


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
def page_visits(request, built_html, tmp_path_factory):
    """One visit to every page of the built book: {page: PageVisit} (tests/book_visits.py)."""
    return _after_build(request, "page_visits", built_html, tmp_path_factory)


@pytest.fixture(scope="session")
def student_html(request, tmp_path_factory) -> Path:
    """The student edition (``DUALARM_EDITION=student``), built without execution."""
    return _after_build(request, "student_html", None, tmp_path_factory)


@pytest.fixture(scope="session")
def lab_release(request, tmp_path_factory):
    """What one release of the gain explorer's K_p slider did in JupyterLab
    (tests/lab_explorer.py); needs no book build."""
    return _after_build(request, "lab_release", None, tmp_path_factory)


@pytest.fixture(scope="session")
def pdf_sample(request, built_html, tmp_path_factory):
    """(path, page reports) of tools/build_pdf.py's sample printed from the built book."""
    return _after_build(request, "pdf_sample", built_html, tmp_path_factory)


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
    # No autosave: an open chapter would otherwise be saved back through jupytext, which
    # rewrites its header (jupytext_version, line wrapping) in the repository's book/.
    docmanager = tmp / "settings" / "@jupyterlab" / "docmanager-extension"
    docmanager.mkdir(parents=True, exist_ok=True)
    (docmanager / "plugin.jupyterlab-settings").write_text('{"autosave": false}\n')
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
