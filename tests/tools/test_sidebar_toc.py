"""tools/sidebar_toc.py: the sidebar made from the titles-only tables of contents is the one
Sphinx makes from the full ones, on a small project with every shape of contents it prunes:
nested sections, a toctree inside a section, an ``only`` directive, a page's own ``tocdepth``."""

from __future__ import annotations

import io

import pytest

from tests import load_tool

PAGES = {
    "index": "Book\n====\n\n.. toctree::\n   :caption: Part\n   :numbered:\n\n   a\n   b\n   c\n",
    "a": "A\n=\n\nA.1\n---\n\nA.1.1\n^^^^^\n\ntext\n\nA.2\n---\n\n.. toctree::\n\n   a_sub\n",
    "a_sub": "A sub\n=====\n\nA sub.1\n-------\n\ntext\n",
    "b": "B\n=\n\n.. only:: html\n\n   B.1\n   ---\n\n   text\n\nB.2\n---\n\ntext\n",
    "c": ":tocdepth: 1\n\nC\n=\n\nC.1\n---\n\n.. toctree::\n\n   c_sub\n",
    "c_sub": "C sub\n=====\n\ntext\n",
}


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    from sphinx.application import Sphinx

    src = tmp_path_factory.mktemp("toc")
    (src / "conf.py").write_text("html_theme = 'basic'\n")
    for name, text in PAGES.items():
        (src / f"{name}.rst").write_text(text)
    out = src / "_build"
    app = Sphinx(src, src, out / "html", out / "doctrees", "html", status=io.StringIO())
    app.build()
    return app


def _sidebar(app, docname: str) -> str:
    from sphinx.environment.adapters.toctree import global_toctree_for_doc

    kwargs = dict(collapse=False, includehidden=True, maxdepth=4, titles_only=True)
    tree = global_toctree_for_doc(app.env, docname, app.builder, **kwargs)
    return app.builder.render_partial(tree)["fragment"]


def test_titles_only_tocs_give_sphinxs_sidebar(app):
    from sphinx import addnodes

    sidebar_toc = load_tool("sidebar_toc")
    env = app.env
    full = env.tocs
    pruned = sidebar_toc.titles_only_tocs(env)
    # the sections are gone, the toctree below them stays
    assert pruned["a"].astext().split() == ["A"] and "A.1.1" in full["a"].astext()
    assert len(list(pruned["a"].findall(addnodes.toctree))) == 1
    assert pruned["b"] is full["b"] and pruned["c"] is full["c"]  # only, tocdepth: kept whole
    for docname in PAGES:
        want = _sidebar(app, docname)
        env.tocs = pruned
        try:
            got = _sidebar(app, docname)
        finally:
            env.tocs = full
        assert got == want, docname
        # a toctree below a section is in the sidebar; c's tocdepth of 1 leaves c_sub out
        assert "A sub" in got and "A.1" not in got and "C sub" not in got
