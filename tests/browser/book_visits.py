"""One visit to every page of the built book, in headless Chromium, served from 127.0.0.1 only.

Each visit gathers what several tests assert, so that no page is loaded twice:

* the page works offline (tests/browser/test_offline.py): no request to another host, no console or
  page error, no failed response, MathJax has typeset all math (no raw ``\\(`` left, no MathJax
  error), every image loaded, the widgets rendered from their build-time state;
* no dead control that looks alive (tests/browser/test_static.py): every enabled control in a
  cell's output changes what the reader sees. In scope are range inputs, ipywidgets sliders
  (their ``role="slider"`` handles), buttons and selects inside a cell's output. Out of scope
  are the theme's own controls (search, navigation, mode and fullscreen toggles, download, the
  copy buttons of code cells, the toggle buttons of hidden cells and dropdowns: they show, hide
  or copy page text by design) and the controls inside iframes (the 3D replay's player, tested
  in tests/browser/test_simulation.py). A control counts as enabled unless it is disabled, inside an
  ``inert`` subtree, hidden, or ``aria-disabled``. "What the reader sees" is the text, images and
  canvas pixels of the control's cell output, minus the control's own readout;
* the alt text of every image in a cell's output, inside the widgets too
  (tests/browser/test_explorers.py);
* the page at 400 px (a phone; tests/browser/test_narrow.py and tests/browser/test_explorers.py):
  what is cut or off the screen, and how far each explorer reaches past the article's column.

A visit loads the page at 1200 px, inspects it, runs axe-core, lists the images' alt text and
marks the enabled controls, then narrows the viewport to 400 px and probes the layout there. A
page with controls is widened back to 1200 px before they are tried (so that they act on the
layout they had when loaded, and the probe sees the page as loaded, before any control has
moved); a page without (most of them) is left narrow, as a relayout of a page full of
typeset math costs about a second of CPU. The page follows the resize as it
follows a phone's rotation: the theme and the book's CSS by media queries, the explorers' charts
by their resize observers, and tools/static/dualarm.js restacks the wide tables on every
resize; so the probe at 400 px finds what a fresh load at 400 px would (for the stacked
tables, tests/browser/test_narrow.py checks both ways).

The pages are shared out over two threads, each with a browser of its own (playwright's sync
API is per thread), as this machine has two cores. These browsers draw on the CPU
(:data:`tests.chromium.CPU_DRAWING`): no visit runs WebGL, since the 3D replay starts only when
the reader opens it, and no visit opens it.
"""

from __future__ import annotations

import queue
import re
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlparse

from tests import ROOT
from tests.chromium import CHROMIUM, CPU_DRAWING_ARGS, record_outside

#: axe-core, vendored by tools/vendor_assets.py (kept out of the built book's static files).
AXE_JS = ROOT / "_vendor" / "axe-core" / "axe.min.js"
LOCAL_HOSTS = {"127.0.0.1"}
WORKERS = 2
SOURCE_SAMPLE = 4  # highlighted source pages visited besides their index (see book_pages)

#: The viewport of a visit, and the narrow one (a phone) of its layout probe.
WIDE = {"width": 1200, "height": 900}
NARROW = {"width": 400, "height": 900}
#: The explorers and widgets, left out of the narrow page probe (:data:`OFF_SCREEN`): their
#: own probe (:data:`EXPLORER_FIT`) checks them.
NARROW_SKIP = (
    ".dualarm-static-explorer, .dualarm-sliding1d-grid, .dualarm-replay-box, .jupyter-widgets"
)
#: The explorers' root elements, by kind (:data:`EXPLORER_FIT`).
EXPLORER_ROOTS = (
    ".dualarm-static-explorer, .dualarm-browser-explorer, .dualarm-explorer,"
    " .dualarm-reaching-explorer,"
    " .dualarm-static-grid, .dualarm-reaching-grid, .dualarm-sliding1d-live,"
    " .dualarm-sliding1d-grid, .dualarm-pose-slider, .dualarm-pose-browser,"
    " .dualarm-sliding1d-browser"
)

# Run in the page after it has loaded: waits for MathJax and the widget manager, then reports.
INSPECT = """
async () => {
  const out = {problems: []};
  if (document.querySelector('.math')) {
    if (!window.MathJax || !window.MathJax.startup) {
      out.problems.push('the page has math but MathJax did not load');
    } else {
      await window.MathJax.startup.promise;
    }
  }
  const views = document.querySelectorAll(
      'script[type="application/vnd.jupyter.widget-view+json"]').length;
  if (views) {
    const t0 = Date.now();
    while (document.querySelectorAll('.jupyter-widgets').length < views
           && Date.now() - t0 < 20000) {
      await new Promise(r => setTimeout(r, 100));
    }
    const shown = document.querySelectorAll('.jupyter-widgets').length;
    if (shown < views) out.problems.push(`${shown} of ${views} widgets rendered`);
    for (const e of document.querySelectorAll('.jupyter-widgets .widget-error, .widget-error'))
      out.problems.push('widget error: ' + e.textContent.trim().slice(0, 200));
  }
  for (const e of document.querySelectorAll('.math')) {
    if (!e.querySelector('mjx-container'))
      out.problems.push('math not typeset: ' + e.textContent.trim().slice(0, 80));
  }
  for (const e of document.querySelectorAll('mjx-merror'))
    out.problems.push('MathJax error: ' + (e.getAttribute('data-mjx-error') || e.textContent));
  // Raw TeX left in the prose (code blocks may legitimately contain it).
  const prose = document.body.cloneNode(true);
  for (const e of prose.querySelectorAll('pre, code, script, style, mjx-container, textarea'))
    e.remove();
  for (const tex of ['\\\\(', '\\\\[', '\\\\begin{']) {
    const i = prose.textContent.indexOf(tex);
    if (i >= 0) out.problems.push('raw TeX in the page: ' + prose.textContent.slice(i, i + 60));
  }
  for (const img of document.images) {
    img.loading = 'eager';
    try { await img.decode(); } catch (err) {}
    if (!img.complete || img.naturalWidth === 0)
      out.problems.push('image not loaded: ' + img.src.slice(0, 120));
  }
  out.math = document.querySelectorAll('mjx-container').length;
  out.images = document.images.length;
  out.widgets = views;
  return out;
}
"""

# Waits until the widgets and the explorers' charts of the page are drawn (at most 60 s).
EXPLORERS_READY = """
async () => {
  const views = document.querySelectorAll(
      'script[type="application/vnd.jupyter.widget-view+json"]').length;
  const t0 = Date.now();
  while (Date.now() - t0 < 60000) {
    const shown = document.querySelectorAll('.jupyter-widgets').length;
    const boards = [...document.querySelectorAll(
        '.dualarm-live-dashboard, .dualarm-browser-explorer')];
    if (shown >= views && boards.every(b => b.dataset.revision)) break;
    await new Promise(r => setTimeout(r, 200));
  }
  const boards = document.querySelectorAll('.dualarm-live-dashboard, .dualarm-browser-explorer');
  if (views || boards.length)
    await new Promise(r => setTimeout(r, 500));  // the resize observers' redraw
}
"""

# Every image in a cell's output: [inside a widget, its alt text].
OUTPUT_IMAGES = """() => [...document.querySelectorAll('.cell_output img, .output img')]
  .map(i => [i.closest('.jupyter-widgets') !== null, (i.alt || '').trim()])"""

# Everything on the page that is cut or off the screen, outside ``skip`` (what "cut" and "off
# the screen" mean: tests/browser/test_narrow.py). MathJax's own clipped parts are left out: a
# stretchy bracket is drawn by clipping repeated glyphs.
OFF_SCREEN = """(skip) => {
  const out = [];
  const vw = document.documentElement.clientWidth;
  if (document.documentElement.scrollWidth > vw + 1)
    out.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${vw}`);
  const main = document.querySelector('main') || document.body;
  const name = (el) => `${el.tagName}.${String(el.className).slice(0, 30)} ` +
                       `"${(el.textContent || '').trim().slice(0, 40)}"`;
  const scrolledBox = (el) => {
    for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
      const ox = getComputedStyle(p).overflowX;
      if ((ox === 'auto' || ox === 'scroll') && p.tagName !== 'TABLE'
          && !p.classList.contains('pst-scrollable-table-container')) return p;
    }
    return null;
  };
  for (const el of main.querySelectorAll('*')) {
    if (el.closest(skip) || el.tagName.startsWith('MJX-')) continue;
    // a closed drawer (the page's contents on a phone) is hidden until opened: not on screen
    if (!el.checkVisibility({visibilityProperty: true})) continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    const ox = getComputedStyle(el).overflowX;
    if ((ox === 'hidden' || ox === 'clip') && el.scrollWidth > el.clientWidth + 1)
      out.push(`cut (${el.scrollWidth} > ${el.clientWidth}): ${name(el)}`);
    else if (r.right > vw + 1 && !scrolledBox(el))
      out.push(`beyond the edge (${Math.round(r.right)} > ${vw}): ${name(el)}`);
  }
  for (const t of main.querySelectorAll('table')) {
    if (t.closest(skip)) continue;
    const box = t.parentElement;
    if (box.scrollWidth > box.clientWidth + 1 || t.getBoundingClientRect().right > vw + 1)
      out.push(`a table wider than the screen: "${t.textContent.trim().slice(0, 40)}"`);
  }
  return out;
}"""

# For each explorer (the elements ``sel``): its kind, width, how far it or anything shown in it
# reaches past the article's column (or the viewport), by what, and how far it scrolls sideways.
EXPLORER_FIT = """
(sel) => {
  const column = document.querySelector('.bd-article') || document.querySelector('main');
  const right = Math.min(column.getBoundingClientRect().right, window.innerWidth);
  return [...document.querySelectorAll(sel)].map(el => {
    const box = el.getBoundingClientRect();
    let worst = box.right, what = el.className;
    for (const d of el.querySelectorAll('*')) {
      const r = d.getBoundingClientRect();
      if (r.width === 0 || d.closest('[hidden]')) continue;  // not shown (e.g. other panels)
      if (r.right > worst) { worst = r.right; what = d.tagName + '.' + d.className; }
    }
    return {cls: el.className.split(' ').find(c => c.startsWith('dualarm-')),
            width: Math.round(box.width), over: Math.round(worst - right), what,
            scroll: el.scrollWidth - el.clientWidth};
  });
}
"""

# Every URL the page has loaded so far: itself, then each resource (scripts, styles, fonts,
# images, the widget manager's modules), cached or not.
LOADED = """
() => [location.href, ...performance.getEntriesByType('resource').map(e => e.name)]
"""

# axe-core's violations on the page as it is, each node with its selector and its impact.
AXE = """
async () => {
  const r = await window.axe.run(document, {resultTypes: ['violations']});
  return r.violations.map(v => ({
    id: v.id, impact: v.impact, help: v.help,
    nodes: v.nodes.map(n => ({target: n.target.join(' '), impact: n.impact,
                              html: n.html.slice(0, 300)})),
  }));
}
"""

# Marks every enabled control in a cell's output with data-dualarm-probe="k"; returns their count.
CONTROLS = """
() => {
  const article = document.querySelector('article') || document.querySelector('main');
  if (!article) return 0;
  const all = article.querySelectorAll(
    'input, button, select, textarea, [role="slider"], [role="button"]');
  let n = 0;
  for (const el of all) {
    const themed = el.closest('.copybtn, .toggle-button, .headerlink, summary, .dropdown,'
      + ' .toggle-hidden, .cell_input, .sd-dropdown, .admonition.toggle');
    const inOutput = el.closest('.cell_output, .output');
    const enabled = !el.disabled && !el.closest('[inert]') && el.offsetParent !== null
      && el.getAttribute('aria-disabled') !== 'true';
    if (themed || !inOutput || !enabled) continue;
    el.dataset.dualarmProbe = String(n++);
  }
  return n;
}
"""

# What the reader sees of control k's cell output: hashes of its text (without the control's
# own readout), of its shown images and of its canvases' pixels.
VIEW = """
(probe) => {
  const el = document.querySelector(`[data-dualarm-probe="${probe}"]`);
  const box = el.closest('.cell_output') || el.closest('.output');
  const own = el.closest('.widget-slider, .dse-slider, .widget-hslider, label');
  const readout = own ? own.querySelector('.widget-readout, .dse-readout, output') : null;
  if (readout) readout.style.visibility = 'hidden';
  const text = box.innerText;
  if (readout) readout.style.visibility = '';
  const hash = (s) => {
    let h = 0;
    for (let i = 0; i < s.length; i++) h = (h * 31 + s.charCodeAt(i)) | 0;
    return h;
  };
  const shown = (e) => e.offsetParent !== null && e.getBoundingClientRect().width > 0;
  const imgs = [...box.querySelectorAll('img')].filter(shown).map(i => hash(i.src));
  const canv = [...box.querySelectorAll('canvas')].filter(shown).map(c => hash(c.toDataURL()));
  return JSON.stringify([hash(text), imgs, canv]);
}
"""

_REDIRECT = re.compile(r'<meta http-equiv="Refresh" content="0; url=([^"]+)"', re.I)
_SKIP = ("_static", "_sources", "_images", "reports")


def book_pages(html: Path) -> list[str]:
    """The pages to visit, relative to ``html``: every page of the book but a pure redirect
    (index.html; its target must exist: AssertionError otherwise), and of the highlighted
    source pages that viewcode writes from one template (``_modules/``: no math, widget,
    image or control; the static checks of tests/book/test_build.py read every one of them) the
    index and :data:`SOURCE_SAMPLE` others spread over the list."""
    out, sources = [], []
    for page in sorted(html.rglob("*.html")):
        rel = page.relative_to(html)
        if rel.parts[0] in _SKIP:
            continue
        redirect = _REDIRECT.search(page.read_text(errors="replace")[:500])
        if redirect:
            target = (page.parent / redirect.group(1)).resolve()
            assert target.is_file(), f"{rel} redirects to a missing page {redirect.group(1)}"
            continue
        if rel.parts[0] == "_modules" and rel.as_posix() != "_modules/index.html":
            sources.append(rel.as_posix())
        else:
            out.append(rel.as_posix())
    step = max(1, len(sources) // SOURCE_SAMPLE)
    return sorted(out + sources[::step][:SOURCE_SAMPLE])


@dataclass
class Control:
    """One enabled control of a page: its probe number, tag and whether it changed the view."""

    index: int
    tag: str
    changed: bool


@dataclass
class PageVisit:
    """What one visit to a page found."""

    path: str
    problems: list[str] = field(default_factory=list)
    math: int = 0
    images: int = 0
    widgets: int = 0
    controls: list[Control] = field(default_factory=list)
    outside: list[str] = field(default_factory=list)  # requests to other hosts (failed)
    seconds: float = 0.0  # the visit's wall time
    #: What the page loads, file by file (path under the book: bytes), the page itself included.
    loads: dict[str, int] = field(default_factory=dict)
    #: axe-core's violations: [{id, impact, help, nodes: [{target, impact, html}]}].
    axe: list[dict] = field(default_factory=list)
    #: Every image in a cell's output: (inside a widget, its alt text).
    output_images: list[tuple[bool, str]] = field(default_factory=list)
    #: The viewport's width of the narrow probe (:data:`NARROW`), px.
    narrow_width: int = 0
    #: What is cut or off the screen at that width (:data:`OFF_SCREEN`, explorers left out).
    narrow: list[str] = field(default_factory=list)
    #: Each explorer at that width: {cls, width, over, what, scroll} (:data:`EXPLORER_FIT`).
    explorers: list[dict] = field(default_factory=list)

    @property
    def weight(self) -> int:
        """The bytes the page transfers with everything it loads."""
        return sum(self.loads.values())

    def axe_nodes(self, impacts=("serious", "critical")) -> list[tuple[str, dict]]:
        """(rule, node) of every violating node of one of ``impacts``."""
        return [
            (v["id"], n)
            for v in self.axe
            for n in v["nodes"]
            if (n.get("impact") or v["impact"]) in impacts
        ]


def _settle(page) -> None:
    page.wait_for_timeout(250)
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => r()))")


# Resolves after the second animation frame: the resize event, the resize observers and the
# layout they cause have all run by then.
_TWO_FRAMES = """() => new Promise(r => requestAnimationFrame(
  () => requestAnimationFrame(() => r())))"""


def resize(page, viewport: dict) -> None:
    """Set ``page``'s viewport and wait until the page has followed (its resize handlers and
    observers, and the charts they redraw)."""
    page.set_viewport_size(viewport)
    page.evaluate(_TWO_FRAMES)
    page.wait_for_timeout(300)
    page.evaluate(_TWO_FRAMES)


def _look_narrow(page, result: PageVisit, *, widen_back: bool) -> None:
    """The page at :data:`NARROW`: what is cut or off the screen, and each explorer's fit;
    then back at :data:`WIDE` if ``widen_back``."""
    resize(page, NARROW)
    result.narrow_width = page.evaluate("() => window.innerWidth")
    result.narrow = page.evaluate(OFF_SCREEN, NARROW_SKIP)
    result.explorers = page.evaluate(EXPLORER_FIT, EXPLORER_ROOTS)
    if widen_back:
        resize(page, WIDE)


def _try_controls(page, count: int) -> list[Control]:
    """Try each of the ``count`` controls that :data:`CONTROLS` marked."""
    controls = []
    for k in range(count):
        el = page.locator(f'[data-dualarm-probe="{k}"]')
        el.scroll_into_view_if_needed()
        before = page.evaluate(VIEW, str(k))
        tag = el.evaluate("e => e.tagName + (e.type ? ':' + e.type : '')")
        if tag.startswith("BUTTON") or tag == "INPUT:button":
            el.click()
            _settle(page)
            changed = page.evaluate(VIEW, str(k)) != before
        else:
            el.focus()
            page.keyboard.press("ArrowRight")
            _settle(page)
            changed = page.evaluate(VIEW, str(k)) != before
            if not changed:  # at the end of its range: go the other way
                page.keyboard.press("ArrowLeft")
                page.keyboard.press("ArrowLeft")
                _settle(page)
                changed = page.evaluate(VIEW, str(k)) != before
        controls.append(Control(k, tag, changed))
    return controls


class _Tab:
    """One browser page, reused for visit after visit, whose listeners report to the visit
    under way (``problems``)."""

    def __init__(self, context) -> None:
        self.context = context
        self.problems: list[str] = []
        page = self.page = context.new_page()
        page.on("console", lambda m: m.type == "error" and self._add(f"console error: {m.text}"))
        page.on("pageerror", lambda e: self._add(f"page error: {e}"))
        page.on("response", lambda r: r.status >= 400 and self._add(f"HTTP {r.status}: {r.url}"))
        page.on(
            "requestfailed",  # requests to other hosts are reported in the context's outside list
            lambda r: (
                urlparse(r.url).hostname in LOCAL_HOSTS
                and self._add(f"request failed: {r.url} {r.failure}")
            ),
        )
        page.on(
            "websocket",
            lambda ws: (
                urlparse(ws.url).hostname not in LOCAL_HOSTS
                and self._add(f"websocket to another host: {ws.url}")
            ),
        )

    def _add(self, problem: str) -> None:
        self.problems.append(problem)


def loaded_files(urls: list[str], html: Path, base_url: str) -> dict[str, int]:
    """{path under ``html``: bytes} of the ``urls`` a page loaded from ``base_url``."""
    out = {}
    for url in urls:
        if not url.startswith(base_url):
            continue
        rel = unquote(urlparse(url).path)[len(urlparse(base_url).path) :]
        path = html / (rel or "index.html")
        if path.is_dir():
            path = path / "index.html"
        if path.is_file():
            out[path.relative_to(html).as_posix()] = path.stat().st_size
    return out


def visit(tab: _Tab, url: str, rel: str, html: Path | None = None, base_url: str = "") -> PageVisit:
    """Open ``url`` in ``tab`` (whose context lists ``outside``), inspect the
    page (and, with ``html``, the book's folder served at ``base_url``, what it loads), run
    axe-core on it, list the alt text of its output images, mark its enabled controls, probe its
    layout at 400 px, then try each of the controls back at 1200 px (see the module docstring
    for the order); what it loaded is read last, so that what the page fetches late (MathJax's
    fonts, the widgets' modules) is counted however slowly the machine runs."""
    result = PageVisit(rel)
    t0 = time.monotonic()
    tab.problems = result.problems
    start = len(tab.context.outside)
    page = tab.page
    if page.viewport_size != WIDE:  # the last visit left it narrow: cheap on a blank page
        page.set_viewport_size(dict(WIDE))
    page.goto(url, wait_until="load", timeout=60_000)
    report = page.evaluate(INSPECT)
    result.problems.extend(report.pop("problems"))
    result.math, result.images, result.widgets = report["math"], report["images"], report["widgets"]
    page.add_script_tag(path=str(AXE_JS))
    result.axe = page.evaluate(AXE)
    page.evaluate(EXPLORERS_READY)
    result.output_images = [(inside, alt) for inside, alt in page.evaluate(OUTPUT_IMAGES)]
    count = page.evaluate(CONTROLS)  # marked on the page as loaded
    _look_narrow(page, result, widen_back=count > 0)
    result.controls = _try_controls(page, count)
    page.wait_for_timeout(300)  # let late console messages arrive
    if html is not None:  # at the end: what the page loads late (fonts, modules) is in by now
        result.loads = loaded_files(page.evaluate(LOADED), html, base_url)
    result.outside = tab.context.outside[start:]
    # Leaving the page aborts what it still loads (the favicon, say): not a problem of the page.
    tab.problems = []
    page.goto("about:blank")
    result.seconds = time.monotonic() - t0
    return result


def guarded_context(browser):
    """A new context (:data:`WIDE`) whose requests to other hosts fail and are listed in
    ``outside`` (:func:`tests.chromium.record_outside`)."""
    ctx = browser.new_context(viewport=dict(WIDE))
    ctx.outside = record_outside(ctx)
    return ctx


def visit_every_page(html: Path, base_url: str, workers: int = WORKERS) -> dict[str, PageVisit]:
    """:func:`visit` each of :func:`book_pages`, over ``workers`` threads; {page: visit}."""
    from playwright.sync_api import sync_playwright

    todo: queue.Queue[str] = queue.Queue()
    for rel in book_pages(html):
        todo.put(rel)
    visits: dict[str, PageVisit] = {}
    errors: list[BaseException] = []

    def work() -> None:
        try:
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=CHROMIUM, args=CPU_DRAWING_ARGS)
                try:
                    tab = _Tab(guarded_context(browser))
                    while True:
                        try:
                            rel = todo.get_nowait()
                        except queue.Empty:
                            return
                        visits[rel] = visit(tab, base_url + rel, rel, html, base_url)
                finally:
                    browser.close()
        except BaseException as exc:  # reported by the caller, with the page list unfinished
            errors.append(exc)

    threads = [threading.Thread(target=work) for _ in range(workers)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return dict(sorted(visits.items()))
