"""The README's JupyterLab command opens the chapters as notebooks.

``JUPYTER_CONFIG_PATH=.jupyter jupyter lab`` (from the repository root) reads the repository's
``.jupyter/labconfig/default_setting_overrides.json``, which makes jupytext's "Jupytext Notebook"
the default viewer of Markdown files. The test starts that server on 127.0.0.1 with a token and
with the user's own JupyterLab settings and workspaces kept out of the way, checks the override
through the settings and contents REST APIs, and then double-clicks a chapter in the file
browser of headless Chromium and waits for a notebook panel. The server is the session's
``jupyterlab`` fixture, the page with the chapter opened its ``opened_chapter``
(tests/lab/conftest.py), which tests/lab/test_wall_explorer.py goes on with.
"""

from __future__ import annotations

import re

import pytest

CHAPTER = "01_problem.md"

pytestmark = [pytest.mark.browser, pytest.mark.timeout(600)]


def test_override_makes_markdown_open_as_notebook(jupyterlab):
    plugin = jupyterlab.get("lab/api/settings/@jupyterlab/docmanager-extension:plugin")
    default = plugin["schema"]["properties"]["defaultViewers"]["default"]
    assert default.get("markdown") == "Jupytext Notebook", default


def test_tests_turn_autosave_off(jupyterlab):
    """A test that opens a chapter must not save it back into the repository's book/."""
    plugin = jupyterlab.get("lab/api/settings/@jupyterlab/docmanager-extension:plugin")
    assert plugin["settings"].get("autosave") is False, plugin["settings"]


def test_chapter_is_served_as_a_notebook(jupyterlab):
    model = jupyterlab.get(f"api/contents/book/{CHAPTER}?type=notebook&content=1")
    assert model["type"] == "notebook"
    assert any(c["cell_type"] == "code" for c in model["content"]["cells"])


def test_double_click_opens_a_notebook(opened_chapter):
    page = opened_chapter.page
    panel = page.locator(".jp-NotebookPanel").filter(has=page.locator(".jp-Cell"))
    panel.first.wait_for(state="visible", timeout=120_000)
    # The tab shows the chapter, and no text editor was opened instead.
    name = opened_chapter.path.name
    tab = page.locator(".lm-TabBar-tab", has_text=re.compile(re.escape(name)))
    assert tab.count() >= 1
    assert page.locator(".jp-MainAreaWidget .jp-FileEditor:visible").count() == 0
    # JupyterLab renders the cells of a long notebook lazily: wait for more than one.
    page.wait_for_function(
        "() => document.querySelectorAll('.jp-NotebookPanel .jp-Cell').length > 1",
        timeout=60_000,
    )
    assert page.outside == []
    assert opened_chapter.path.read_bytes() == opened_chapter.text
