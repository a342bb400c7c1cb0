"""Sphinx extension: the book's navigation sidebar, drawn from the page titles only.

Every page of the book (the chapters, the API reference, the source pages of ``_modules/``)
shows the whole book in its left sidebar. The theme asks Sphinx for it with
``toctree(titles_only=True, ...)``: a list of every page's title, without the pages' sections.
Sphinx makes it by copying each page's whole table of contents (every section, and on the API
pages an entry for every documented function) and then deleting all but the title, once per
page written: about half the CPU time of writing the book went into copies thrown away.

Here the ``toctree`` function of each page's template context reads, for ``titles_only``,
each page's table of contents as it is after that deletion (:func:`titles_only_toc`, made once
per build), so Sphinx copies only what it keeps. The sidebar is the same, node for node: the
deletion is Sphinx's own (``_entries_from_toctree``), applied before the copy instead of
after it. A page whose contents the copy itself would change first (a ``tocdepth`` of its own,
an ``only`` directive in its contents) keeps its full table of contents.
"""

from __future__ import annotations

from typing import Any

from docutils import nodes
from sphinx import addnodes
from sphinx.application import Sphinx


def titles_only_toc(toc: nodes.bullet_list) -> nodes.bullet_list:
    """A copy of a page's table of contents with only what ``titles_only`` keeps of it: the
    top-level title(s) and the ``toctree`` nodes below them, as Sphinx prunes it."""
    toc = toc.deepcopy()
    for top_level in toc.children:
        if len(top_level) > 1:
            if subtrees := list(top_level.findall(addnodes.toctree)):
                top_level[1][:] = subtrees
            else:
                top_level.pop(1)
    return toc


def titles_only_tocs(env) -> dict[str, nodes.bullet_list]:
    """{docname: its :func:`titles_only_toc`} of every page of ``env``; a page whose contents the
    copy would change before the deletion (a ``tocdepth`` of its own, an ``only`` directive)
    keeps its full table of contents."""
    return {
        docname: toc
        if env.metadata[docname].get("tocdepth", 0) or any(toc.findall(addnodes.only))
        else titles_only_toc(toc)
        for docname, toc in env.tocs.items()
    }


def _titles_only_tocs(app: Sphinx) -> dict[str, nodes.bullet_list]:
    """:func:`titles_only_tocs`, made at the first page written (every page is read by then)."""
    tocs = getattr(app, "_dualarm_titles_tocs", None)
    if tocs is None:
        tocs = app._dualarm_titles_tocs = titles_only_tocs(app.env)
    return tocs


def _on_page_context(app: Sphinx, pagename, templatename, context, doctree) -> None:
    toctree = context.get("toctree")
    if toctree is None:
        return

    def titles_toctree(**kwargs: Any) -> str:
        if kwargs.get("titles_only") is not True:
            return toctree(**kwargs)
        env = app.env
        full = env.tocs
        env.tocs = _titles_only_tocs(app)
        try:
            return toctree(**kwargs)
        finally:
            env.tocs = full

    context["toctree"] = titles_toctree


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("html-page-context", _on_page_context)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
