"""Browser tests of the explorers in the built book, offline: narrow pages, dark mode, charts
that look interactive and are, and alt text on the images inside widgets.

* At 400 px width (a phone) no explorer runs off the page: every explorer of chapters 1, 2, 8
  and 9 and everything inside it ends within the article's column and within the viewport
  (the widths are printed).
* In dark mode (what the theme's button does: ``data-theme="dark"`` on ``<html>``) the
  explorers follow the page: their background is the page's dark one, their text light with
  a contrast of at least 4.5:1, and the uPlot charts redraw their axes in the dark palette's
  light grey instead of the light palette's dark grey (counted in their pixels); back in
  light mode they return.
* The uPlot charts of the static book (chapter 8's static explorer and chapter 9's gain
  explorer, run in the browser) zoom when dragged across, zoom out on a double-click, and
  hide a curve when its legend entry is clicked, and the gain explorer's sliders are enabled.
* Every image inside a cell's output (the widgets' PNG panels included) has alt text.

The pages come from the session's book build (``built_html``, ``book_url`` in tests/conftest.py).
"""

from __future__ import annotations

import pytest

from dualarm.views.style import chart_colors
from tests.browser.book_visits import EXPLORER_ROOTS as EXPLORERS
from tests.browser.book_visits import EXPLORERS_READY as READY

pytestmark = [pytest.mark.book, pytest.mark.browser]

PAGES = (
    "book/01_problem.html",
    "book/02_sliding_mode_1d.html",
    "book/08_reaching_time.html",
    "book/09_simulation.html",
)
#: The pages of the dark-mode and chart tests.
CHART_PAGES = ("book/08_reaching_time.html", "book/09_simulation.html")


def test_explorers_fit_a_400px_page(page_visits):
    """Every explorer of every page, probed at 400 px in the page's visit
    (tests/browser/book_visits.py), and at least one on each of :data:`PAGES`."""
    assert set(PAGES) <= set(page_visits)
    found = []
    for rel, v in page_visits.items():
        assert v.explorers or rel not in PAGES, rel
        for r in v.explorers:
            found.append((rel, r))
            print(
                f"\n{rel} at {v.narrow_width} px: {r['cls']} {r['width']} px wide, "
                f"{max(r['over'], 0)} px past the column"
            )
    over = [(rel, r) for rel, r in found if r["over"] > 1 or r["scroll"] > 1]
    assert not over, over
    kinds = {r["cls"] for _, r in found}
    assert {"dualarm-static-explorer", "dualarm-browser-explorer"} <= kinds


@pytest.fixture(scope="module")
def chart_page(module_page):
    """``chart_page(rel)``: the page ``rel`` of :data:`CHART_PAGES`, loaded once for this
    module's tests (which leave it as they found it: light mode, the full time range, every
    curve shown), its widgets and charts drawn."""

    def get(rel):
        page = module_page(rel)
        page.evaluate(READY)
        return page

    return get


# The luminance of a CSS colour, and the mean luminance of a canvas's drawn pixels.
LUMINANCE = """
(() => {
  const lin = (c) => (c /= 255) <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  const lum = (rgb) => 0.2126 * lin(rgb[0]) + 0.7152 * lin(rgb[1]) + 0.0722 * lin(rgb[2]);
  const parse = (s) => s.match(/[\\d.]+/g).slice(0, 3).map(Number);
  // the first opaque background behind el
  const background = (el) => {
    for (let e = el; e; e = e.parentElement) {
      const c = getComputedStyle(e).backgroundColor;
      const a = c.match(/[\\d.]+/g);
      if (a && (a.length < 4 || Number(a[3]) > 0.5)) return parse(c);
    }
    return [255, 255, 255];
  };
  // how many of a canvas's opaque pixels are the colour hex (r + g + b within 12)
  const ink = (canvas, hex) => {
    const want = [1, 3, 5].map(i => parseInt(hex.slice(i, i + 2), 16));
    const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] < 200) continue;
      if (Math.abs(d[i] - want[0]) + Math.abs(d[i + 1] - want[1]) + Math.abs(d[i + 2] - want[2])
          <= 12) n++;
    }
    return n;
  };
  return {lum, parse, background, ink};
})()
"""

COLORS = (
    """
([sel, light, dark]) => {
  const L = """
    + LUMINANCE
    + """;
  return [...document.querySelectorAll(sel)].map(el => {
    const text = el.querySelector('.dualarm-status, .widget-label, .u-title') || el;
    const fg = L.lum(L.parse(getComputedStyle(text).color));
    const bg = L.lum(L.background(text));
    const canvases = [...el.querySelectorAll('canvas')];
    const count = (hex) => canvases.reduce((n, c) => n + L.ink(c, hex), 0);
    return {cls: el.className.split(' ').find(c => c.startsWith('dualarm-')),
            bg, contrast: (Math.max(fg, bg) + 0.05) / (Math.min(fg, bg) + 0.05),
            ink: canvases.length ? {light: count(light), dark: count(dark)} : null};
  });
}
"""
)


def _set_mode(page, mode: str) -> None:
    page.evaluate(
        "(m) => { document.documentElement.dataset.theme = m;"
        " document.documentElement.dataset.mode = m; }",
        mode,
    )
    page.wait_for_timeout(400)


def test_explorers_follow_dark_mode(chart_page):
    # the charts' axis text: dark grey on the light page, light grey on the dark one
    text = {mode: p["text"] for mode, p in chart_colors().items()}
    probe = [EXPLORERS, text["light"], text["dark"]]
    for rel in CHART_PAGES:
        page = chart_page(rel)
        light = page.evaluate(COLORS, probe)
        _set_mode(page, "dark")
        dark = page.evaluate(COLORS, probe)
        _set_mode(page, "light")
        again = page.evaluate(COLORS, probe)
        for a, b, c in zip(light, dark, again, strict=True):
            print(
                f"\n{rel} {a['cls']}: background luminance {a['bg']:.2f} -> {b['bg']:.2f}, "
                f"text contrast {a['contrast']:.1f} -> {b['contrast']:.1f}"
                + (f", chart text pixels {a['ink']} -> {b['ink']}" if a["ink"] else "")
            )
            assert a["bg"] > 0.8 and b["bg"] < 0.05, (rel, a, b)
            assert a["contrast"] >= 4.5 and b["contrast"] >= 4.5, (rel, a, b)
            if a["ink"] is not None:  # the charts redrawn in the dark palette, and back
                assert a["ink"]["light"] > 10 * max(a["ink"]["dark"], 10), (rel, a)
                assert b["ink"]["dark"] > 10 * max(b["ink"]["light"], 10), (rel, b)
                assert c["ink"]["light"] == pytest.approx(a["ink"]["light"], rel=0.05)
        assert page.outside == []


RANGE = "el => [Number(el.dataset.xMin), Number(el.dataset.xMax)]"


def _drag_and_back(page, chart) -> dict:
    """Drag across the middle fifth of ``chart``'s plot area, then double-click it: the time
    range shown before, after the drag and after the double-click."""
    before = chart.evaluate(RANGE)
    box = chart.locator(".u-over").bounding_box()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + 0.3 * box["width"], y)
    page.mouse.down()
    page.mouse.move(box["x"] + 0.5 * box["width"], y, steps=5)
    page.mouse.up()
    page.wait_for_timeout(200)
    zoomed = chart.evaluate(RANGE)
    page.mouse.dblclick(box["x"] + 0.5 * box["width"], y)
    page.wait_for_timeout(200)
    return {"before": before, "zoomed": zoomed, "back": chart.evaluate(RANGE)}


@pytest.mark.parametrize(
    ("rel", "root"),
    [
        ("book/08_reaching_time.html", ".dualarm-static-explorer"),
        ("book/09_simulation.html", ".dualarm-browser-explorer"),
    ],
)
def test_charts_that_look_interactive_are(chart_page, rel, root):
    page = chart_page(rel)
    el = page.locator(root).first
    chart = el.locator(".dualarm-chart").first
    chart.scroll_into_view_if_needed()
    z = _drag_and_back(page, chart)
    print(f"\n{rel}: time range {z['before']} -> dragged {z['zoomed']} -> double-click {z['back']}")
    assert z["zoomed"][1] - z["zoomed"][0] < 0.5 * (z["before"][1] - z["before"][0]), z
    assert z["back"] == pytest.approx(z["before"]), z
    entry = chart.locator(".u-legend .u-series").nth(1)
    entry.click()
    assert "u-off" in (entry.get_attribute("class") or "")
    entry.click()
    assert "u-off" not in (entry.get_attribute("class") or "")
    if "09" in rel:  # the explorer's own sliders act: none is disabled
        assert page.locator(".dualarm-browser-explorer input:disabled").count() == 0
    assert page.outside == []


def test_images_inside_widgets_have_alt_text(page_visits):
    """Every image in a cell's output on every page (listed in its visit,
    tests/browser/book_visits.py, once its widgets and charts were drawn) has alt text."""
    assert set(PAGES) <= set(page_visits)
    missing = {
        rel: [alt for _, alt in v.output_images if len(alt.split()) < 4]
        for rel, v in page_visits.items()
    }
    missing = {rel: alts for rel, alts in missing.items() if alts}
    assert not missing, missing
    counts = {rel: sum(inside for inside, _ in page_visits[rel].output_images) for rel in PAGES}
    print(f"\nimages shown inside widgets, each with alt text: {counts}")
    # each page shows at least one (a widget stack shows only its chosen panel; the others'
    # <img> tags sit in the widget state, which tests/book/test_accessibility.py reads)
    assert all(counts.values()), counts
