"""The README's JupyterLab command opens the chapters as notebooks.

``JUPYTER_CONFIG_PATH=.jupyter jupyter lab`` (from the repository root) reads the repository's
``.jupyter/labconfig/default_setting_overrides.json``, which makes jupytext's "Jupytext Notebook"
the default viewer of Markdown files. The test starts that server on 127.0.0.1 with a token and
with the user's own JupyterLab settings and workspaces kept out of the way, checks the override
through the settings and contents REST APIs, and then double-clicks a chapter in the file
browser of headless Chromium and waits for a notebook panel.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTER = "01_problem.md"

pytestmark = [pytest.mark.browser, pytest.mark.timeout(600)]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str, token: str) -> dict:
    req = urllib.request.Request(url, headers={"Authorization": f"token {token}"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("lab")
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ)
    env.update(
        JUPYTER_CONFIG_PATH=".jupyter",  # exactly as in the README, relative to the repo root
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
    log = open(tmp / "lab.log", "w")  # noqa: SIM115 - closed below
    # Its own process group: the kernels it starts can be stopped with it.
    proc = subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
    )
    base = f"http://127.0.0.1:{port}/"
    try:
        deadline = time.monotonic() + 120
        while True:
            if proc.poll() is not None:
                pytest.fail("jupyter lab exited:\n" + (tmp / "lab.log").read_text()[-3000:])
            try:
                _get(base + "api/status", token)
                break
            except OSError:
                if time.monotonic() > deadline:
                    pytest.fail("jupyter lab did not answer in 120 s")
                time.sleep(0.5)
        yield base, token
    finally:
        _stop(proc, base, token)
        log.close()


def _stop(proc: subprocess.Popen, base: str, token: str) -> None:
    """Shut the kernels and the server down; the server's own shutdown can hang on an
    extension, so after a grace period the process group gets SIGTERM, then SIGKILL."""
    headers = {"Authorization": f"token {token}"}
    try:
        for kernel in _get(base + "api/kernels", token):
            req = urllib.request.Request(
                base + f"api/kernels/{kernel['id']}", method="DELETE", headers=headers
            )
            urllib.request.urlopen(req, timeout=10).close()
        req = urllib.request.Request(base + "api/shutdown", method="POST", headers=headers)
        urllib.request.urlopen(req, timeout=10).close()
        proc.wait(timeout=5)
    except (OSError, subprocess.TimeoutExpired):
        for sig in (signal.SIGTERM, signal.SIGKILL):
            if proc.poll() is not None:
                break
            os.killpg(proc.pid, sig)
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                pass


def test_override_makes_markdown_open_as_notebook(lab):
    base, token = lab
    plugin = _get(base + "lab/api/settings/@jupyterlab/docmanager-extension:plugin", token)
    default = plugin["schema"]["properties"]["defaultViewers"]["default"]
    assert default.get("markdown") == "Jupytext Notebook", default


def test_chapter_is_served_as_a_notebook(lab):
    base, token = lab
    model = _get(base + f"api/contents/book/{CHAPTER}?type=notebook&content=1", token)
    assert model["type"] == "notebook"
    assert any(c["cell_type"] == "code" for c in model["content"]["cells"])


def test_double_click_opens_a_notebook(lab, browser):
    base, token = lab
    context = browser.new_context(viewport={"width": 1400, "height": 900})
    page = context.new_page()
    try:
        page.goto(f"{base}lab?token={token}", wait_until="domcontentloaded", timeout=120_000)
        listing = page.locator(".jp-DirListing-content")
        listing.get_by_text("book", exact=True).dblclick(timeout=120_000)
        listing.get_by_text(CHAPTER, exact=True).dblclick(timeout=60_000)
        panel = page.locator(".jp-NotebookPanel").filter(has=page.locator(".jp-Cell"))
        panel.first.wait_for(state="visible", timeout=120_000)
        # The tab shows the chapter, and no text editor was opened instead.
        tab = page.locator(".lm-TabBar-tab", has_text=re.compile(re.escape(CHAPTER)))
        assert tab.count() >= 1
        assert page.locator(".jp-MainAreaWidget .jp-FileEditor:visible").count() == 0
        # JupyterLab renders the cells of a long notebook lazily: wait for more than one.
        page.wait_for_function(
            "() => document.querySelectorAll('.jp-NotebookPanel .jp-Cell').length > 1",
            timeout=60_000,
        )
    finally:
        context.close()
