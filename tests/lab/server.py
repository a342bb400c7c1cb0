"""JupyterLab started as the README says, on 127.0.0.1 with a random token (the ``jupyterlab``
fixture of tests/lab/conftest.py, and tests/lab/lab_explorer.py)."""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests import ROOT
from tests.chromium import open_offline_page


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
    and runtime files are kept out of the way in ``tmp``, and so are the checkpoints of the
    chapters it opens. Yields a :class:`LabServer`."""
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
        # JupyterLab checkpoints a notebook as it opens it: into tmp, not beside the chapters
        f"--FileCheckpoints.checkpoint_dir={tmp / 'checkpoints'}",
    ]
    # The repository's settings do not allow root (JupyterLab's default); CI containers run as
    # root, so the tests say so themselves.
    if os.geteuid() == 0:
        cmd.append("--allow-root")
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


@contextlib.contextmanager
def open_chapter(browser, lab: LabServer, chapter: str, workspace: str):
    """JupyterLab's page at ``workspace`` (a fresh layout), 1400 x 1000, that may not leave
    127.0.0.1 (:func:`tests.chromium.open_offline_page`; its websockets to the server are
    allowed), with book/``chapter`` opened as a reader opens it: a double-click on ``book`` in
    the file browser, then one on the chapter. Yields the page; closed afterwards."""
    with open_offline_page(
        browser,
        lab.lab_url(workspace=workspace),
        viewport={"width": 1400, "height": 1000},
        wait_until="domcontentloaded",
        timeout=120_000,
        local_websockets=True,
    ) as page:
        listing = page.locator(".jp-DirListing-content")
        listing.get_by_text("book", exact=True).dblclick(timeout=120_000)
        listing.get_by_text(chapter, exact=True).dblclick(timeout=60_000)
        yield page
