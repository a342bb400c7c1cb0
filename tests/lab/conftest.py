"""Fixtures of the JupyterLab tests: one server for the session, and the releases of the gain
explorer's slider done in the background after the book build (tests/schedule.py).

The releases are timed on a machine that no other test is using, as a reader's would be: the
background job starts the JupyterLab server, opens the page, opens the chapter and runs it down
to the explorer while the other tests go on, then waits for :data:`QUIET`, which the
JupyterLab test sets when it runs, before it releases the slider (the page, drawn on the CPU,
is idle while it waits). That test is among the last (it waits for a background job, and the
lab job is the last of them), so the book build, the other jobs and every test before it are
done by then.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests import ROOT, load_tool
from tests.lab.server import open_chapter, run_jupyterlab
from tests.schedule import background

#: Set by :func:`quiet_machine`: the releases may be timed now.
QUIET = threading.Event()


@background(needs_build=False)
def lab_release(html: None, tmp: Path):
    """What one release of the gain explorer's K_p slider did in JupyterLab
    (tests/lab/lab_explorer.py, with uPlot vendored first, as every book build does, so that the
    dashboard is drawn in the browser); needs no book build."""
    from tests.lab.lab_explorer import release_slider

    load_tool("vendor_assets").ensure_vendored(log=lambda *_: None)
    return release_slider(tmp, quiet=QUIET)


@pytest.fixture(scope="session")
def quiet_machine():
    """Say that the tests before this one are done: ask for it before ``lab_release`` (a session
    fixture, so that pytest sets it up before ``lab_release``, in the order asked)."""
    QUIET.set()


@pytest.fixture(scope="session")
def jupyterlab(tmp_path_factory):
    """One JupyterLab server for the session (see :func:`run_jupyterlab`)."""
    with run_jupyterlab(tmp_path_factory.mktemp("lab")) as lab:
        yield lab


#: The chapter the JupyterLab tests open from the file browser: the transfer chapter, whose live
#: explorer tests/lab/test_wall_explorer.py runs.
LAB_CHAPTER = "14_wall_transfer.md"


@dataclass(frozen=True)
class OpenedChapter:
    """JupyterLab's page with :data:`LAB_CHAPTER` opened, and the chapter's file as it was
    before (a test must not write it: autosave is off in the tests' settings)."""

    page: object
    path: Path
    text: bytes


@pytest.fixture(scope="session")
def opened_chapter(jupyterlab, browser):
    """JupyterLab in headless Chromium with :data:`LAB_CHAPTER` opened as a reader opens it, by
    double-clicks in the file browser (:func:`tests.lab.server.open_chapter`). One page for the
    session: tests/lab/test_jupyterlab.py checks that the chapter opened as a notebook, and
    tests/lab/test_wall_explorer.py runs its live explorer there. ``page.outside`` lists every
    request and websocket to another host since the page was opened."""
    path = ROOT / "book" / LAB_CHAPTER
    text = path.read_bytes()
    with open_chapter(browser, jupyterlab, LAB_CHAPTER, workspace="chapter") as page:
        yield OpenedChapter(page, path, text)
