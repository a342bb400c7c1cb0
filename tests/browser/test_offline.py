"""Every page of the built book, in headless Chromium, served from 127.0.0.1 only.

Per page: no request to any other host, no console error and no page error, no failed
response, MathJax has typeset all math (no raw ``\\(`` left, no MathJax error), every image
loaded, and widgets rendered from their build-time state. The pages are visited once for this
test and tests/browser/test_static.py's control check (``page_visits``,
tests/browser/book_visits.py).
"""

from __future__ import annotations

import pytest

from tests.browser.book_visits import guarded_context

pytestmark = [pytest.mark.book, pytest.mark.browser, pytest.mark.timeout(3600)]


def test_every_page_works_offline(page_visits):
    assert "book/intro.html" in page_visits and len(page_visits) >= 4
    failures = {
        rel: v.problems + [f"request to another host (blocked): {u}" for u in v.outside]
        for rel, v in page_visits.items()
        if v.problems or v.outside
    }
    if failures:
        text = "\n".join(f"{rel}:\n  " + "\n  ".join(ps) for rel, ps in failures.items())
        pytest.fail(
            f"{len(failures)} of {len(page_visits)} pages have problems:\n{text}", pytrace=False
        )
    # The checks above are only meaningful if the book does have math, images and widgets.
    seen = {
        k: sum(getattr(v, k) for v in page_visits.values()) for k in ("math", "images", "widgets")
    }
    assert seen["math"] > 0 and seen["images"] > 0 and seen["widgets"] > 0, seen


@pytest.fixture(scope="module")
def context(browser):
    """A context whose requests to other hosts fail and are listed in ``outside``."""
    ctx = guarded_context(browser)
    yield ctx
    ctx.close()


def test_vendored_viser_client_loads_offline(context, book_url):
    """The single-file viser client (for recordings) loads with no request to another host."""
    start = len(context.outside)
    page = context.new_page()
    try:
        page.goto(book_url + "_static/viser-client/index.html", wait_until="load", timeout=60_000)
        page.wait_for_timeout(2000)
        title = page.title()
    finally:
        page.close()
    assert not context.outside[start:], context.outside[start:]
    assert title is not None


def test_a_request_to_another_host_fails_and_is_listed(context):
    """The guard of every page: a request to another host is listed, and fails (no host name
    but 127.0.0.1's resolves in the suite's Chromium), while the HTTP cache stays on."""
    start = len(context.outside)
    page = context.new_page()
    failed: list[str] = []
    page.on("requestfailed", lambda r: failed.append(r.url))
    try:
        page.set_content(
            '<img src="http://example.org/a.png">'
            "<script>fetch('https://cdn.example.net/x.js').catch(() => {})</script>"
        )
        page.wait_for_function("() => document.images[0].complete", timeout=30_000)
        page.wait_for_timeout(500)
    finally:
        page.close()
    wanted = {"http://example.org/a.png", "https://cdn.example.net/x.js"}
    assert set(context.outside[start:]) == wanted
    assert wanted <= set(failed)
