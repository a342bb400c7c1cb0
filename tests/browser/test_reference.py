"""Browser tests of the API reference (book/api/) and the equation map, offline, at 1300 px.

A role such as :func:`simulate` in a docstring is a link, the properties of Gains are on the
page, each page has its contents column, and nothing runs off the right edge of the content
area (a table or code block that scrolls counts as running off). The pages come from the
session's book build (``built_html`` and ``book_url`` in tests/schedule.py).
"""

from __future__ import annotations

import pytest

from tests import ROOT

pytestmark = [pytest.mark.book, pytest.mark.browser]

VIEWPORT = {"width": 1300, "height": 900}

# Elements of the article that are wider than it, or that scroll sideways.
_OVERFLOW = """() => {
  const art = document.querySelector('article.bd-article');
  const right = art.getBoundingClientRect().right;
  const out = [];
  for (const el of art.querySelectorAll('*')) {
    if (el.closest('mjx-assistive-mml')) continue;  // MathJax's hidden copy for screen readers
    const r = el.getBoundingClientRect();
    const name = el.tagName + '.' + String(el.className).slice(0, 40) + ' ' +
                 (el.textContent || '').trim().slice(0, 40);
    if (r.width > 0 && r.right > right + 1) out.push('past the edge: ' + name);
    const ox = getComputedStyle(el).overflowX;
    if (ox !== 'visible' && el.scrollWidth > el.clientWidth + 1)
      out.push('scrolls ' + el.scrollWidth + ' > ' + el.clientWidth + ': ' + name);
  }
  return out;
}"""


TIMEOUT = 120_000  # ms per page load: the machine may be busy with the rest of the suite


def _open(offline_page, book_url, rel):
    return offline_page(f"{book_url.rstrip('/')}/{rel}", viewport=VIEWPORT, timeout=TIMEOUT)


# What the role and Gains tests read of their pages (playwright's "visible": rendered, with a box).
_FACTS = """() => {
  const shown = (e) => !!e && e.checkVisibility({visibilityProperty: true})
    && e.getBoundingClientRect().width > 0 && e.getBoundingClientRect().height > 0;
  const count = (sel) => document.querySelectorAll(sel).length;
  const gains = {};
  for (const name of ['Delta_vector', 'R_matrix', 'precision_band']) {
    const e = document.getElementById(`dualarm.control.gains.Gains.${name}`);
    gains[name] = {shown: shown(e), text: e ? e.innerText : ''};
  }
  return {funcLinks: count('a[href="#dualarm.sim.loop.simulate"] code.py-func'),
          classLinks: count('a[href="#dualarm.sim.result.SimResult"] code.py-class'),
          article: document.querySelector('article').innerText, gains,
          toc: count('#pst-page-toc-nav a'),
          tocShown: shown(document.querySelector('#pst-page-toc-nav a'))};
}"""


@pytest.fixture(scope="module")
def api_pages(offline_page, built_html, book_url) -> dict:
    """{page name: (what :data:`_FACTS` reads, what :data:`_OVERFLOW` finds)} of every API page
    (``book/api/dualarm*.html``), each loaded once, one after the other, at 1300 px."""
    pages = sorted(p.name for p in (built_html / "book" / "api").glob("dualarm*.html"))
    out = {}
    with _open(offline_page, book_url, "book/api/index.html") as page:
        for name in pages:
            page.goto(f"{book_url.rstrip('/')}/book/api/{name}", timeout=TIMEOUT)
            out[name] = (page.evaluate(_FACTS), page.evaluate(_OVERFLOW))
        assert page.outside == []
    return out


def test_func_roles_in_docstrings_are_links(api_pages):
    facts, _ = api_pages["dualarm.sim.html"]
    # the loop module docstring's :func:`simulate` and :class:`dualarm.sim.result.SimResult`
    assert facts["funcLinks"] >= 1
    assert facts["classLinks"] >= 1
    assert ":func:" not in facts["article"] and ":class:" not in facts["article"]


def test_gains_properties_are_documented(api_pages):
    facts, _ = api_pages["dualarm.control.html"]
    for name, entry in facts["gains"].items():
        assert entry["shown"], name
        assert "property" in entry["text"], name


def test_api_pages_have_contents_and_do_not_overflow(api_pages):
    pages = sorted(api_pages)
    # one page per subpackage, each built from its source in book/api/
    sources = sorted(f"{p.stem}.html" for p in (ROOT / "book" / "api").glob("dualarm*.md"))
    assert len(sources) >= 10 and pages == sources, (pages, sources)
    problems = {}
    for name, (facts, over) in api_pages.items():
        if facts["toc"] < 1 or not facts["tocShown"]:
            problems[name] = ["no visible on-page contents"]
        if over:
            problems.setdefault(name, []).extend(over[:5])
    assert not problems, problems


def test_equation_map_is_typeset_linked_and_fits(offline_page, built_html, book_url):
    with _open(offline_page, book_url, "book/17_equation_map.html") as page:
        page.wait_for_function(
            "document.querySelectorAll('table.eqmap mjx-container').length >= 38",
            timeout=30_000,
        )
        rows = page.locator("table.eqmap tbody tr")
        assert rows.count() == 38
        for i in (0, 12, 37):  # (1), (13), (38): number links to the equation in its chapter
            link = rows.nth(i).locator("td").first.locator("a")
            assert link.inner_text() == f"({i + 1})"
            assert link.get_attribute("href").endswith(f"#equation-eq-{i + 1}")
        api_links = page.locator('table.eqmap a[href*="api/dualarm."]')
        assert api_links.count() >= 38
        assert page.locator("table.eqmap").inner_text().count("::test_") >= 38
        assert page.evaluate(_OVERFLOW) == []
