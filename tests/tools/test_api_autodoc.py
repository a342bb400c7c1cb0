"""tools/api_autodoc.py: the nodes of an ``{eval-rst}`` block belong to the page's document (the
rest of the extension runs in every book build, see tests/book/)."""

from __future__ import annotations

import pickle

from tests import load_tool


def _foreign(doctree) -> list:
    """The nodes of ``doctree`` whose document is another one."""
    return [node for node in doctree.findall() if node.document is not doctree]


def test_eval_rst_nodes_are_adopted_by_the_page():
    from docutils.core import publish_doctree
    from myst_parser.parsers.docutils_ import Parser

    source = "# A page\n\n```{eval-rst}\n* an item with *emphasis*\n* another\n```\n"
    doctree = publish_doctree(source, parser=Parser(), settings_overrides={"report_level": 5})
    # myst-parser leaves them on its scratch document, which pickles along with the page
    assert _foreign(doctree)
    load_tool("api_autodoc").adopt_eval_rst_nodes(None, doctree)
    assert _foreign(doctree) == []
    again = pickle.loads(pickle.dumps(doctree))
    assert _foreign(again) == []
    assert again.astext() == doctree.astext() and "another" in again.astext()
