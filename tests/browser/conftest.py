"""Fixtures of the browser tests: one visit to every built page, made in the background once the
session's book build is done (tests/schedule.py), and a built page shared by a module's tests."""

from __future__ import annotations

import contextlib
from pathlib import Path

import pytest

from tests.chromium import open_offline_page, serve
from tests.schedule import background


@background()
def page_visits(html: Path, tmp: Path) -> dict:
    """One visit to every page of the built book: {page: PageVisit}
    (:func:`tests.browser.book_visits.visit_every_page`, the book served on 127.0.0.1)."""
    from tests.browser.book_visits import visit_every_page

    with serve(html) as url:
        return visit_every_page(html, url)


@pytest.fixture(scope="module")
def module_page(browser, book_url):
    """``module_page(rel)``: the built page ``rel`` (a path under the book), opened by
    :func:`tests.chromium.open_offline_page` (1200 x 900, ``page.outside`` lists its requests to
    other hosts) the first time one of the requesting module's tests asks for it, and kept open
    for the module's other tests. A big chapter's load costs seconds of CPU; the tests that
    share a page each act on parts of it that the others do not read, or put back what they
    change (each module says which)."""
    with contextlib.ExitStack() as stack:
        pages = {}

        def get(rel: str):
            if rel not in pages:
                url = f"{book_url.rstrip('/')}/{rel}"
                # the pages of many precomputed panels load slowly on a loaded machine
                pages[rel] = stack.enter_context(open_offline_page(browser, url, timeout=120_000))
            return pages[rel]

        yield get
