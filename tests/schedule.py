"""pytest plugin (declared in the root conftest.py): the order of the slow work of the suite.

The book build (``jupyter-book build . -W -n --keep-going``) is the slowest step of the suite and
needs only one core, so when a selected test asks for ``book_build`` the build starts in a
subprocess as soon as the session starts (for the whole suite, the README's test command, even
before the collection of the tests), and the unit tests run meanwhile on the other core.
The build executes every chapter, once: the chapters' own tests then read the build's result
(see :func:`pytest_collection_modifyitems`) rather than executing each chapter a second time.

The slow work that comes after the build (visiting every built page, the student edition, the
PDF sample, the JupyterLab release) is declared where its tests are, in ``tests/book/``,
``tests/browser/`` and ``tests/lab/``, with :func:`background`: each such job becomes a session
fixture, and when the session builds the book the jobs that its selected tests use run one after
the other in a thread of their own once the build is done, while the unit tests still run.

A session that builds the book ends its report with this schedule as it ran: when the build and
each background job started and ended, and when the main thread reached the tests of the built
book and those of the background jobs (:func:`pytest_terminal_summary`), so that the log of a
run shows which of the two threads held the end of the session.
"""

from __future__ import annotations

import contextlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests import ROOT

BUILD_TIMEOUT = 3600.0  # seconds for the whole book build
#: The session's clock: the schedule's report (:func:`pytest_terminal_summary`) counts from it.
T0 = time.monotonic()
#: The build's own test: run first among the tests that wait for the build.
BUILD_TEST = ROOT / "tests" / "book" / "test_build.py"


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
        #: (start, end) of the build, seconds since :data:`T0`, once it is done.
        self.span: tuple[float, float] | None = None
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
            self.span = (self.t0 - T0, time.monotonic() - T0)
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


@dataclass(frozen=True)
class Job:
    """Slow work behind a session fixture: ``run(html, tmp)``, ``html`` the built book, or None
    for a job that needs no build (``needs_build=False``)."""

    run: Callable[[Path | None, Path], object]
    needs_build: bool


#: The background jobs declared with :func:`background` by the conftests collected so far, by
#: the name of their session fixture.
JOBS: dict[str, Job] = {}


def background(*, needs_build: bool = True):
    """Declare ``job(html, tmp)`` as slow work done after the book build, in the background.

    The decorated function becomes the session fixture of its name. When the session builds the
    book, the fixture's value is computed in the background thread once the build is done (see
    the module docstring); otherwise it is computed when a test first asks for it. ``html`` is
    the built book (the fixture then depends on ``built_html``), or None with
    ``needs_build=False``; ``tmp`` is a fresh temporary folder.
    """

    def wrap(job: Callable[[Path | None, Path], object]):
        name = job.__name__
        JOBS[name] = Job(job, needs_build)
        if needs_build:

            def fixture(request, built_html, tmp_path_factory):
                return _job_result(request, name, built_html, tmp_path_factory)

        else:

            def fixture(request, tmp_path_factory):
                return _job_result(request, name, None, tmp_path_factory)

        fixture.__doc__ = job.__doc__
        return pytest.fixture(scope="session", name=name)(fixture)

    return wrap


class _AfterBuild:
    """The :data:`JOBS` ``names``, started in one background thread once ``build`` is done;
    :meth:`result` waits for one (and raises what it raised)."""

    def __init__(self, build: _Build, names: list[str], tmp_path_factory) -> None:
        from concurrent.futures import ThreadPoolExecutor

        self._pool = ThreadPoolExecutor(1, thread_name_prefix="after-build")
        #: {job name: (start, end)}, seconds since :data:`T0`, of the jobs that ran.
        self.spans: dict[str, tuple[float, float]] = {}
        self._futures = {
            name: self._pool.submit(self._run, build, name, tmp_path_factory.mktemp(name))
            for name in names
        }

    def _run(self, build: _Build, name: str, tmp: Path):
        result = build.result()
        job = JOBS[name]
        start = time.monotonic() - T0
        try:
            if not job.needs_build:
                return job.run(None, tmp)
            if not (result.html / "index.html").exists():
                raise RuntimeError(f"{name}: the book build left no index.html")
            return job.run(result.html, tmp)
        finally:
            self.spans[name] = (start, time.monotonic() - T0)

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


def _job_result(request, name: str, html: Path | None, tmp_path_factory):
    """The result of job ``name`` on the built book ``html``: from the background thread when
    the session started it, else computed here."""
    jobs = request.config.stash.get(_AFTER_KEY, None)
    if jobs is not None and name in jobs:
        return jobs.result(name)
    return JOBS[name].run(html, tmp_path_factory.mktemp(name))


def _uses_after_build(item) -> bool:
    """The test waits for a background job."""
    return bool(JOBS.keys() & set(getattr(item, "fixturenames", ())))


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
            Path(i.path) != BUILD_TEST,
            not _is_chapter(i),
            _uses_after_build(i),
        )
    )
    items[:] = [i for i, flag in zip(items, is_late, strict=True) if not flag] + late
    waiting = [i for i in late if _uses_after_build(i)]
    _MILESTONES.clear()
    if late:
        _MILESTONES[late[0].nodeid] = "the tests of the built book start (main thread)"
    if waiting:
        _MILESTONES[waiting[0].nodeid] = "the tests of the background jobs start (main thread)"


#: {node id: what its start marks} of the first tests of the late groups, and, once they have
#: started, {what: seconds since T0} in :data:`_REACHED`.
_MILESTONES: dict[str, str] = {}
_REACHED: dict[str, float] = {}


def pytest_runtest_logstart(nodeid, location):
    if nodeid in _MILESTONES:
        _REACHED.setdefault(_MILESTONES[nodeid], time.monotonic() - T0)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    """When the session built the book: when the build, each background job and the late groups
    of tests ran, in seconds since the plugin was loaded, so that a log shows the critical path."""
    build = config.stash.get(_BUILD_KEY, None)
    if build is None:
        return
    jobs = config.stash.get(_AFTER_KEY, None)
    rows = [("the book build", *build.span)] if build.span else []
    spans = jobs.spans if jobs is not None else {}
    rows += [(f"background job {name}", *span) for name, span in spans.items()]
    rows += [(what, at, None) for what, at in _REACHED.items()]
    rows.append(("the session ends", time.monotonic() - T0, None))
    terminalreporter.write_sep("=", "schedule (s since the session started)")
    for what, start, end in sorted(rows, key=lambda r: r[1]):
        when = f"{start:7.0f}" + (f" - {end:7.0f} ({end - start:.0f} s)" if end is not None else "")
        terminalreporter.write_line(f"{when}  {what}")


_BEFORE_COLLECTION_KEY = pytest.StashKey["_Build | None"]()


def _whole_suite(config) -> bool:
    """The README's test command: no paths (the configured testpaths), no -k, -m or
    --deselect, so that every test is selected, those of the built book among them."""
    opt = config.option
    return (
        config.args_source == pytest.Config.ArgsSource.TESTPATHS
        and not (opt.keyword or opt.markexpr or opt.deselect or opt.collectonly)
        and not getattr(opt, "lf", False)
    )


@pytest.hookimpl(trylast=True)  # after the other plugins have configured the session
def pytest_configure(config):
    """For the whole suite, start the book build before the collection: the collection of the
    suite's modules takes about a minute on one core, during which the build has the other."""
    if _whole_suite(config):
        # the session's tmp_path_factory exists only once the session starts: a folder of its own
        output = Path(tempfile.mkdtemp(prefix="dualarm-book-"))
        config.stash[_BEFORE_COLLECTION_KEY] = _Build(output)


def pytest_unconfigure(config):
    build = config.stash.get(_BEFORE_COLLECTION_KEY, None)
    if build is not None:
        build.stop()
        shutil.rmtree(build.output, ignore_errors=True)


@pytest.fixture(scope="session", autouse=True)
def _start_book_build_early(request, tmp_path_factory):
    """Start the build at once if any selected test needs it (see the module docstring), or
    keep the one started before the collection."""
    build = jobs = None
    items = request.session.items
    started = request.config.stash.get(_BEFORE_COLLECTION_KEY, None)
    if any(_needs_build(item) for item in items):
        build = started or _Build(tmp_path_factory.mktemp("book"))
    elif started is not None:  # no selected test needs it after all
        started.stop()
    if build is not None:
        used = set().union(*(getattr(item, "fixturenames", ()) for item in items))
        jobs = _AfterBuild(build, [n for n in JOBS if n in used], tmp_path_factory)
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


@pytest.fixture(scope="session")
def book_url(built_html):
    """The built book served on 127.0.0.1 (:func:`tests.chromium.serve`)."""
    from tests.chromium import serve

    with serve(built_html) as url:
        yield url
