"""Pages that fit every reader: at 400 px (a phone) nothing on any page is cut or runs off the
screen, and at every width a page has exactly one search box.

"Cut" is content that a box clips (``overflow: hidden`` or ``clip`` with more inside than it
shows); "off the screen" is the page scrolling sideways, or an element beyond the right edge
that no box scrolls to. A wide display formula or code block may scroll sideways in its own box
(its content stays reachable); a table may not, since a reader would not find its last columns
(a wide table is stacked instead, by tools/static/dualarm.js, at load and on every resize). The
explorers and the widgets (``NARROW_SKIP``) are left to their own tests.

Every page is probed at 400 px in its one visit (``page_visits``, tests/browser/book_visits.py),
which narrows the viewport of the page it loaded at 1200 px; that the page then shows what a
fresh load at 400 px shows rests on its following resizes (the stacked tables are checked here
both ways). The pages come from the session's book build (``built_html``, ``book_url``).
"""

from __future__ import annotations

import pytest

from tests.browser.book_visits import NARROW, resize

pytestmark = [pytest.mark.book, pytest.mark.browser]

# The search controls a reader sees (shown, in the viewport's width, not hidden).
_SEARCH_BOXES = """() => [...document.querySelectorAll(
    '.search-button-field, .search-button, .bd-search input[type="search"]')]
  .filter(e => {
    const r = e.getBoundingClientRect();
    return e.offsetParent !== null && r.width > 0 && r.bottom > 0 && r.right > 0;
  }).length"""

TIMEOUT = 120_000  # ms per page load: the machine may be busy with the rest of the suite


def _settle(page) -> None:
    page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
    page.wait_for_timeout(500)  # dualarm.js stacks the wide tables once MathJax is done


def test_nothing_is_cut_or_off_the_screen_at_400_px(page_visits):
    pages = {rel: v for rel, v in page_visits.items() if not rel.startswith("_modules/")}
    assert "book/06_coordinates.html" in pages and "book/18_notation.html" in pages
    widths = {rel: v.narrow_width for rel, v in pages.items() if v.narrow_width != NARROW["width"]}
    assert not widths, widths  # every page was probed at 400 px
    problems = {rel: v.narrow[:8] for rel, v in pages.items() if v.narrow}
    assert not problems, problems


#: A width at which the notation table fits beside the theme's sidebars.
WIDE_ENOUGH = {"width": 1300, "height": 800}


def _assert_stacked(page, stacked: bool) -> None:
    table = _code_table(page)
    assert ("dualarm-stacked" in (table.get_attribute("class") or "")) == stacked
    if stacked:  # the Code column is on the screen, under its name
        code = table.locator("td[data-label='Code']").first
        assert code.is_visible() and code.bounding_box()["x"] + 10 < NARROW["width"]


def test_a_wide_table_is_stacked_and_keeps_its_column_names(offline_page, book_url):
    """The notation table's Code column is on the screen, under its name, at 400 px: loaded at
    that width, or narrowed to it after a load at 1300 px (where it is not stacked); and a
    stacked table is unstacked when the screen widens (a phone rotated)."""
    url = book_url + "book/18_notation.html"
    for first, then in ((NARROW, WIDE_ENOUGH), (WIDE_ENOUGH, NARROW)):
        with offline_page(url, viewport=first, timeout=TIMEOUT) as page:
            _settle(page)
            _assert_stacked(page, first is NARROW)
            resize(page, then)
            _assert_stacked(page, then is NARROW)


def _code_table(page):
    """The first notation table with a Code column (the page opens with narrower tables)."""
    return page.locator("article table").filter(has=page.locator("thead th", has_text="Code")).first


@pytest.mark.parametrize("width", [400, 800, 1200, 1600])
def test_one_search_box_per_page(module_page, width):
    """At each width (the theme shows its search field or button by media queries), the
    chapter page loaded once at 1200 px and resized to it."""
    page = module_page("book/07_vsc_law.html")
    resize(page, {"width": width, "height": 900})
    page.wait_for_timeout(500)
    assert page.evaluate(_SEARCH_BOXES) == 1
