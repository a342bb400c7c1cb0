"""Every figure of the book is numbered, captioned and referred to, so that it can be cited.

A code cell that draws a figure carries, next to its alt text, a caption and a name::

    ---
    mystnb:
      image:
        alt: "what the figure shows"
      figure:
        caption: "what it is, and what to look at"
        name: fig-some-name
    ---

and the text refers to it with ``{numref}`fig-some-name```; a ``{figure}`` directive takes
``:name:`` and a caption.

**What counts as an image of a figure**: every ``<img>`` of a built page whose source is a file
of the book's ``_images/`` folder, where Sphinx puts every picture a code cell draws and every
file of a ``{figure}`` or ``{image}`` directive. **What does not**: the frames of the precomputed
panels and explorers (their pictures are ``data:`` URIs inside a widget or an HTML output, one
state of an interactive element that the text around it introduces), the 3D replay (an
``iframe``), and the theme's icons. The first tests read the chapters' sources (no build); the
last ones read the built book.
"""

from __future__ import annotations

import functools
import re
from html.parser import HTMLParser
from pathlib import Path

import jupytext
import pytest
import yaml

from tests import ROOT

CHAPTERS = sorted((ROOT / "book").glob("*.md"))
MIN_FIGURES = 30  # the book has about 35: fewer found means the search is broken
MIN_CAPTION_WORDS = 15


def _figure_cells() -> list[tuple[str, dict]]:
    """(chapter, mystnb metadata) of every code cell that gives its image alt text."""
    found = []
    for path in CHAPTERS:
        text = path.read_text(encoding="utf-8")
        if "```{code-cell}" not in text:
            continue
        for cell in jupytext.reads(text, fmt="md:myst").cells:
            meta = cell.metadata.get("mystnb", {})
            if cell.cell_type == "code" and "alt" in meta.get("image", {}):
                found.append((path.name, meta))
    return found


def _numrefs() -> set[str]:
    refs = set()
    for path in CHAPTERS + [ROOT / "book" / "intro.md"]:
        refs |= set(re.findall(r"\{numref\}`(?:[^`<]*<)?(fig-[\w-]+)>?`", path.read_text()))
    return refs


def test_every_figure_cell_is_captioned_and_named():
    cells = _figure_cells()
    assert len(cells) >= MIN_FIGURES - 1, f"only {len(cells)} figure cells found"
    bad = [
        f"{chapter}: {meta['image']['alt'][:50]!r}"
        for chapter, meta in cells
        if not str(meta.get("figure", {}).get("name", "")).startswith("fig-")
        or len(str(meta.get("figure", {}).get("caption", "")).split()) < MIN_CAPTION_WORDS
    ]
    assert not bad, "figure cells without a caption or a fig- name:\n" + "\n".join(bad)


def test_figure_names_are_unique_and_referred_to():
    names = [meta["figure"]["name"] for _, meta in _figure_cells() if "figure" in meta]
    names += re.findall(r"^:name: (fig-[\w-]+)$", (ROOT / "book/intro.md").read_text(), re.M)
    assert len(names) == len(set(names)), "two figures share a name"
    unreferred = sorted(set(names) - _numrefs())
    assert not unreferred, f"figures the text never refers to with {{numref}}: {unreferred}"


def test_captions_say_what_to_look_at():
    """A caption names what is drawn and then points the reader at something: "Look at"."""
    missing = [
        meta["figure"]["name"]
        for _, meta in _figure_cells()
        if "look at" not in meta.get("figure", {}).get("caption", "").lower()
    ]
    assert not missing, f"captions that do not say what to look at: {missing}"


def test_caption_metadata_is_plain_yaml_strings():
    """A caption must be one paragraph (myst-nb refuses anything else)."""
    for chapter, meta in _figure_cells():
        caption = meta["figure"]["caption"]
        assert isinstance(caption, str) and "\n\n" not in caption, (chapter, caption[:40])
        yaml.safe_dump(meta)  # round-trips


# --- the built book ------------------------------------------------------------------------


class _Images(HTMLParser):
    """Every <img> of a page with the tags that enclose it, and the ids and captions of the
    page's <figure> elements."""

    VOID = {"img", "br", "hr", "meta", "link", "input", "source", "area", "col", "wbr", "embed"}

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[tuple[str, dict]] = []
        self.images: list[tuple[str, list[tuple[str, dict]]]] = []
        self.figures: dict[str, dict] = {}  # figure id -> {"number", "caption"}
        self._caption: dict | None = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append((attrs.get("src", ""), list(self.stack)))
            return
        if tag in self.VOID:
            return
        self.stack.append((tag, attrs))
        if tag == "figure":
            self.figures[attrs.get("id", f"#{len(self.figures)}")] = {"number": "", "caption": ""}
        if tag == "figcaption":
            fig = next((a for t, a in reversed(self.stack) if t == "figure"), None)
            if fig is not None:
                self._caption = self.figures[fig.get("id", f"#{len(self.figures) - 1}")]

    def handle_endtag(self, tag):
        if tag in self.VOID:
            return
        while self.stack:
            t, _ = self.stack.pop()
            if t == tag:
                break
        if tag == "figcaption":
            self._caption = None

    def handle_data(self, data):
        if self._caption is None:
            return
        classes = " ".join(a.get("class", "") for t, a in self.stack if t == "span")
        key = "number" if "caption-number" in classes else "caption"
        self._caption[key] += data


def _pages(html: Path) -> list[Path]:
    skip = {"_sources", "_static", "_images", "reports"}
    return sorted(p for p in html.rglob("*.html") if not skip & set(p.relative_to(html).parts))


@functools.cache
def figures_of(html: Path) -> tuple[dict, ...]:
    """One entry per image of a figure (see the module docstring) in the built book ``html``:
    its page and source, and the id, number and caption of the <figure> around it (empty when
    there is none). Read once per book: parsing every page takes seconds, and two tests ask."""
    out = []
    for page in _pages(html):
        parser = _Images()
        parser.feed(page.read_text(encoding="utf-8", errors="replace"))
        for src, stack in parser.images:
            if "_images/" not in src or src.startswith("data:"):
                continue
            fig = next((a for t, a in reversed(stack) if t == "figure"), None)
            info = parser.figures.get(fig.get("id", ""), {}) if fig is not None else {}
            out.append(
                {
                    "page": page.relative_to(html).as_posix(),
                    "src": src,
                    "id": fig.get("id", "") if fig is not None else "",
                    "number": " ".join(info.get("number", "").split()),
                    "caption": " ".join(info.get("caption", "").split()),
                }
            )
    return tuple(out)


def numref_targets(html: Path) -> set[str]:
    """The ids that a {numref} link of some page points at."""
    found = set()
    link = re.compile(r'<a\b[^>]*href="[^"#]*#([^"]+)"[^>]*>\s*<span class="std std-numref"')
    for page in _pages(html):
        found |= set(link.findall(page.read_text(encoding="utf-8", errors="replace")))
    return found


@pytest.mark.book
def test_every_image_of_a_figure_is_numbered_and_captioned(built_html):
    figs = figures_of(built_html)
    assert len(figs) >= MIN_FIGURES, f"only {len(figs)} images of figures found"
    bad = [
        f"{f['page']}: {f['src'].rsplit('/', 1)[-1]} (figure {f['id'] or 'none'}, "
        f"number {f['number'] or 'none'}, caption {f['caption'][:40]!r})"
        for f in figs
        if not f["id"]
        or not re.fullmatch(r"Figure [\d.]+", f["number"])
        or len(f["caption"].split()) < MIN_CAPTION_WORDS
    ]
    assert not bad, "images outside a numbered, captioned figure:\n" + "\n".join(bad)
    numbers = [(f["page"], f["number"]) for f in figs]
    assert len(set(numbers)) == len(numbers), "two figures of a page share a number"


@pytest.mark.book
def test_every_figure_is_referred_to_in_the_built_book(built_html):
    ids = {f["id"] for f in figures_of(built_html)}
    missing = sorted(ids - numref_targets(built_html))
    assert not missing, f"figures no {{numref}} link points at: {missing}"
