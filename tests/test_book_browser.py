"""Every page of the built book, in headless Chromium, served from 127.0.0.1 only.

Per page: no request to any other host, no console error and no page error, no failed
response, MathJax has typeset all math (no raw ``\\(`` left, no MathJax error), every image
loaded, and widgets rendered from their build-time state.
"""

from __future__ import annotations

import re
from urllib.parse import urlparse

import pytest

pytestmark = [pytest.mark.book, pytest.mark.browser, pytest.mark.timeout(3600)]

LOCAL_HOSTS = {"127.0.0.1"}

# Run in the page after it has loaded: waits for MathJax and the widget manager, then reports.
_INSPECT = """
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


_REDIRECT = re.compile(r'<meta http-equiv="Refresh" content="0; url=([^"]+)"', re.I)


def _pages(html):
    """Every page of the book; a pure redirect (index.html) is replaced by its target."""
    for page in sorted(html.rglob("*.html")):
        rel = page.relative_to(html)
        if rel.parts[0] in ("_static", "_sources", "_images", "reports"):
            continue
        redirect = _REDIRECT.search(page.read_text(errors="replace")[:500])
        if redirect:
            target = (page.parent / redirect.group(1)).resolve()
            assert target.is_file(), f"{rel} redirects to a missing page {redirect.group(1)}"
            continue
        yield rel.as_posix()


def _check_page(context, url: str) -> tuple[list[str], dict]:
    problems: list[str] = []
    page = context.new_page()
    page.on("console", lambda m: m.type == "error" and problems.append(f"console error: {m.text}"))
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on(
        "response",
        lambda r: r.status >= 400 and problems.append(f"HTTP {r.status}: {r.url}"),
    )
    page.on(
        "requestfailed",  # requests to other hosts are reported by the route guard instead
        lambda r: (
            urlparse(r.url).hostname in LOCAL_HOSTS
            and problems.append(f"request failed: {r.url} {r.failure}")
        ),
    )
    page.on(
        "websocket",
        lambda ws: (
            urlparse(ws.url).hostname not in LOCAL_HOSTS
            and problems.append(f"websocket to another host: {ws.url}")
        ),
    )
    try:
        page.goto(url, wait_until="load", timeout=60_000)
        report = page.evaluate(_INSPECT)
        page.wait_for_timeout(300)  # let late console messages arrive
    finally:
        page.close()
    problems.extend(report.pop("problems"))
    return problems, report


@pytest.fixture(scope="module")
def context(browser):
    ctx = browser.new_context()
    blocked: list[str] = []

    def guard(route):
        url = route.request.url
        if urlparse(url).scheme in ("http", "https", "ws", "wss") and (
            urlparse(url).hostname not in LOCAL_HOSTS
        ):
            blocked.append(url)
            route.abort()
        else:
            route.continue_()

    ctx.route("**/*", guard)
    ctx.blocked = blocked
    yield ctx
    ctx.close()


def test_every_page_works_offline(context, built_html, book_url):
    pages = list(_pages(built_html))
    assert "book/intro.html" in pages and len(pages) >= 4
    failures: dict[str, list[str]] = {}
    seen = {"math": 0, "images": 0, "widgets": 0}
    for rel in pages:
        start = len(context.blocked)
        problems, report = _check_page(context, book_url + rel)
        problems += [f"request to another host (blocked): {u}" for u in context.blocked[start:]]
        if problems:
            failures[rel] = problems
        for k in seen:
            seen[k] += report.get(k, 0)
    if failures:
        text = "\n".join(f"{rel}:\n  " + "\n  ".join(ps) for rel, ps in failures.items())
        pytest.fail(f"{len(failures)} of {len(pages)} pages have problems:\n{text}", pytrace=False)
    # The checks above are only meaningful if the book does have math, images and widgets.
    assert seen["math"] > 0 and seen["images"] > 0 and seen["widgets"] > 0, seen


def test_vendored_viser_client_loads_offline(context, book_url):
    """The single-file viser client (for recordings) loads with no request to another host."""
    start = len(context.blocked)
    page = context.new_page()
    try:
        page.goto(book_url + "_static/viser-client/index.html", wait_until="load", timeout=60_000)
        page.wait_for_timeout(2000)
        title = page.title()
    finally:
        page.close()
    assert not context.blocked[start:], context.blocked[start:]
    assert title is not None
