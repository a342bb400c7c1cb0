"""Build the PDF edition of the book: every page of the HTML book, printed by Chromium.

    python tools/build_pdf.py                  # builds the HTML book, then _build/pdf/dualarm.pdf
    python tools/build_pdf.py --html DIR       # prints an existing HTML build instead

The HTML book is built first (``jupyter-book build .``, the README's build; the cells run there).
Each page, in the order of the table of contents, is then opened in headless Chromium (Debian's
``/usr/bin/chromium`` through playwright, or ``DUALARM_CHROMIUM``) from a server on 127.0.0.1,
so nothing is fetched from the network. Once MathJax has typeset the page and the widgets have
drawn, every widget and the 3D replay are replaced by a still picture of themselves (a
screenshot of their build-time state: a slider shows its value, the replay its first frame), so
the print has no empty widget box. The page is printed (A4, without the navigation) and the
pages are joined with pypdf, one outline entry per page.
"""

from __future__ import annotations

import argparse
import base64
import contextlib
import functools
import http.server
import os
import re
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = os.environ.get("DUALARM_CHROMIUM", "/usr/bin/chromium")

#: Everything that is interactive on a page: top-level widget views and the 3D replay.
WIDGETS = ".jupyter-widgets:not(.jupyter-widgets .jupyter-widgets), .dualarm-replay-box"

#: Print layout: no navigation, code and long lines wrap, every collapsed block open.
PRINT_CSS = """
@page { size: A4; margin: 14mm 12mm; }
.bd-header, .bd-sidebar-primary, .bd-sidebar-secondary, .header-article, .bd-footer,
.bd-footer-article, .prev-next-area, .headerlink, .toggle-button, .cell_input .copybtn,
#pst-back-to-top, .bd-header-announcement { display: none !important; }
.bd-main, .bd-content, .bd-article-container, .bd-page-width { max-width: none !important; }
pre, .highlight pre { white-space: pre-wrap !important; overflow-wrap: anywhere; }
img.dualarm-still { max-width: 100%; height: auto; break-inside: avoid; }
figure, table { break-inside: avoid; }
"""


#: A quick sample: the pages that hold what can go wrong in print (widgets, the 3D replay, the
#: equation map's math, an API page); the test suite prints these.
SAMPLE = [
    "book/intro.html",
    "book/08_reaching_time.html",
    "book/09_simulation.html",
    "book/17_equation_map.html",
    "book/api/dualarm.sim.html",
]

STILL_ALT = "Still picture of an interactive element (open the chapter in JupyterLab to use it)"


@dataclass
class PageReport:
    """What printing one page did."""

    path: str
    title: str = ""
    stills: int = 0  # widgets and replays replaced by a picture
    empty: int = 0  # widget boxes with nothing drawn in them (removed)
    twins: int = 0  # kernel explorers whose browser twin the page shows instead (removed)
    math: int = 0  # typeset formulas (MathJax containers)
    seconds: float = 0.0
    problems: list[str] = field(default_factory=list)


def page_order(html: Path) -> list[str]:
    """The pages of the book, relative to ``html``, in the order of its table of contents."""
    start = html / "book" / "intro.html"
    text = start.read_text(encoding="utf-8")
    nav = text.split('bd-docs-nav"', 1)[1].split("</nav>", 1)[0]
    pages = ["book/intro.html"]
    for href in re.findall(r'<a class="reference internal" href="([^"#]+)"', nav):
        rel = (start.parent / href).resolve().relative_to(html.resolve()).as_posix()
        if rel not in pages:
            pages.append(rel)
    return pages


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:
        pass


@contextlib.contextmanager
def _serve(directory: Path):
    handler = functools.partial(_Quiet, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


_TYPESET = """async () => {
  if (window.MathJax && MathJax.startup) {
    await MathJax.startup.promise;
    if (MathJax.typesetPromise) await MathJax.typesetPromise();
  }
  document.querySelectorAll('details').forEach(d => d.open = true);
  return document.querySelectorAll('mjx-container').length;
}"""


# True for a kernel explorer that the page does not show, as its browser twin
# (dualarm.views.browser_explorers) runs in its place: it prints as the twin's panels.
_TWINNED = """el => {
  if (!el.closest('.dualarm-in-browser')) return false;
  const sel = '.dualarm-explorer, .dualarm-reaching-explorer';
  const k = el.matches(sel) ? el : el.querySelector(sel);
  return !!k && getComputedStyle(k).display === 'none';
}"""


def _wait_for_player(box) -> None:
    """The 3D replay's player (dualarm.views.scene3d.show_recording) starts when its frame comes
    into view: wait for its canvas, and for the first frames to be drawn."""
    frame = box.query_selector("iframe.dualarm-replay").content_frame()
    player = frame.wait_for_selector(".dualarm-replay-player", timeout=120_000).content_frame()
    player.wait_for_selector("canvas", state="visible", timeout=120_000)
    player.wait_for_timeout(1500)


def _freeze(page, report: PageReport) -> None:
    """Replace every widget and replay by a screenshot of itself (or drop an empty one)."""
    for handle in page.query_selector_all(WIDGETS):
        if handle.evaluate(_TWINNED):
            handle.evaluate("el => el.remove()")
            report.twins += 1
            continue
        handle.scroll_into_view_if_needed()
        if handle.evaluate("el => el.matches('.dualarm-replay-box')"):
            _wait_for_player(handle)
        box = handle.bounding_box()
        if box is None or box["width"] < 4 or box["height"] < 4:
            handle.evaluate("el => el.remove()")
            report.empty += 1
            continue
        # a generous timeout: the screenshot waits for the page's fonts, slow on a busy machine
        shot = handle.screenshot(type="png", animations="disabled", timeout=180_000)
        png = base64.b64encode(shot).decode()
        handle.evaluate(
            """(el, [src, w, alt]) => {
                 const img = document.createElement('img');
                 img.src = src; img.className = 'dualarm-still'; img.alt = alt;
                 img.style.width = w + 'px';
                 el.replaceWith(img);
               }""",
            [f"data:image/png;base64,{png}", round(box["width"]), STILL_ALT],
        )
        report.stills += 1


def print_page(context, url: str, rel: str, out: Path) -> PageReport:
    """Print one page of the served book to ``out``."""
    report = PageReport(rel)
    t0 = time.monotonic()
    page = context.new_page()
    page.on("pageerror", lambda e: report.problems.append(f"page error: {e}"))
    try:
        page.goto(url, wait_until="networkidle", timeout=120_000)
        # On a busy machine the page's scripts may still be starting: wait for MathJax, and for
        # the widget manager to draw the views the page holds, before looking for either.
        if page.query_selector("script[src*='mathjax']"):
            page.wait_for_function("() => window.MathJax && MathJax.startup", timeout=120_000)
        report.math = page.evaluate(_TYPESET)
        if page.query_selector('script[type="application/vnd.jupyter.widget-view+json"]'):
            # attached, not visible: a kernel explorer with a browser twin is drawn but hidden
            page.wait_for_selector(".jupyter-widgets", state="attached", timeout=120_000)
        if page.query_selector(WIDGETS):
            page.wait_for_timeout(3000)  # the widget manager and the replay draw asynchronously
            # A dashboard drawn in the browser (dualarm.views.live_dashboard) marks its first run.
            # So does a browser twin of a kernel explorer (dualarm.views.browser_explorers).
            page.wait_for_function(
                "() => [...document.querySelectorAll('.dualarm-live-dashboard,"
                " .dualarm-browser-explorer')].every(b => b.hidden || b.dataset.revision)",
                timeout=120_000,
            )
        page.evaluate("document.fonts.ready")
        _freeze(page, report)
        page.add_style_tag(content=PRINT_CSS)
        page.evaluate("document.fonts.ready")
        images = page.evaluate(
            "() => Array.from(document.images).filter(i => !i.complete || !i.naturalWidth)"
            ".map(i => i.src.slice(0, 80))"
        )
        report.problems += [f"image not loaded: {src}" for src in images]
        report.title = page.title().split(" — ")[0].strip()
        page.pdf(path=str(out), format="A4", print_background=True, prefer_css_page_size=True)
    finally:
        page.close()
    report.seconds = time.monotonic() - t0
    return report


def print_book(html: Path, output: Path, pages: list[str] | None = None) -> list[PageReport]:
    """Print ``pages`` (default: all, in toc order) of the HTML build ``html`` into one PDF."""
    from playwright.sync_api import sync_playwright
    from pypdf import PdfWriter

    pages = pages or page_order(html)
    output.parent.mkdir(parents=True, exist_ok=True)
    parts = output.parent / (output.stem + "-pages")
    parts.mkdir(exist_ok=True)
    reports = []
    with _serve(html) as base, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=["--headless", "--no-sandbox"])
        try:
            context = browser.new_context(viewport={"width": 1000, "height": 1200})
            # Nothing but the local server: a request elsewhere is aborted and reported.
            context.route(
                re.compile(r"^(?!http://127\.0\.0\.1[:/]|data:|about:|blob:).*"),
                lambda route: route.abort(),
            )
            for i, rel in enumerate(pages):
                reports.append(print_page(context, base + rel, rel, parts / f"{i:03d}.pdf"))
        finally:
            browser.close()
    writer = PdfWriter()
    for i, report in enumerate(reports):
        writer.append(str(parts / f"{i:03d}.pdf"), outline_item=report.title or report.path)
    writer.add_metadata({"/Title": "dualarm: VSC coordinated control of two arms"})
    with open(output, "wb") as f:
        writer.write(f)
    return reports


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--html", type=Path, help="an existing HTML build (default: build it)")
    ap.add_argument("--output", type=Path, default=ROOT / "_build" / "pdf" / "dualarm.pdf")
    args = ap.parse_args(argv)
    t0 = time.monotonic()
    html = args.html
    if html is None:
        jb = Path(sys.executable).with_name("jupyter-book")
        subprocess.run([str(jb) if jb.exists() else "jupyter-book", "build", str(ROOT)], check=True)
        html = ROOT / "_build" / "html"
    reports = print_book(html, args.output)
    from pypdf import PdfReader

    n = len(PdfReader(str(args.output)).pages)
    for r in reports:
        if r.problems or r.empty:
            print(f"{r.path}: {r.empty} empty widget boxes; {'; '.join(r.problems)}")
    print(
        f"{args.output}: {n} pages from {len(reports)} HTML pages, "
        f"{sum(r.stills for r in reports)} widgets as stills, {time.monotonic() - t0:.0f} s"
    )
    return 0 if not any(r.problems or r.empty for r in reports) else 1


if __name__ == "__main__":
    sys.exit(main())
