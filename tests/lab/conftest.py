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
from pathlib import Path

import pytest

from tests import load_tool
from tests.lab.server import run_jupyterlab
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
