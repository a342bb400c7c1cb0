"""Browser test of the theorem environments (sphinx-proof) in the built book, offline.

Theorem 1 is stated in the VSC chapter (book/07_vsc_law.md) with the paper's number in its
title; the reaching-time chapter (book/08_reaching_time.md) refers to it, and the reference
must be a link to the theorem's anchor on the other page. The properties keep the paper's
numbers too (Property 5 in the closed-chain chapter, with its proof).
"""

from __future__ import annotations

import pytest

pytestmark = [pytest.mark.book, pytest.mark.browser]

THEOREM_PAGE = "book/07_vsc_law.html"
CITING_PAGE = "book/08_reaching_time.html"


def _open(offline_page, built_html, book_url, page: str):
    assert (built_html / page).exists(), f"the book build has no {page}"
    # "domcontentloaded": the environments are static HTML; no need to wait for MathJax.
    return offline_page(
        f"{book_url.rstrip('/')}/{page}", wait_until="domcontentloaded", timeout=120_000
    )


@pytest.fixture(scope="module")
def theorem_page(offline_page, built_html, book_url):
    """The theorem's page, reached by a click on the first reference to Theorem 1 in the
    reaching-time chapter (the page loads once for both tests of it): (page, the link's text)."""
    assert (built_html / THEOREM_PAGE).exists(), f"the book build has no {THEOREM_PAGE}"
    with _open(offline_page, built_html, book_url, CITING_PAGE) as page:
        links = page.locator("a[href$='07_vsc_law.html#thm-1']")
        links.first.wait_for(state="attached", timeout=30_000)
        text = links.first.inner_text()
        links.first.click()
        page.wait_for_url("**/07_vsc_law.html#thm-1", wait_until="domcontentloaded", timeout=60_000)
        yield page, text


def test_theorem_1_is_rendered_numbered_with_its_anchor(theorem_page):
    page, _ = theorem_page
    box = page.locator("div.proof.theorem").first
    box.wait_for(state="visible", timeout=30_000)
    title = box.locator("p.admonition-title").first.inner_text()
    assert title.startswith("Theorem 1"), title
    assert box.get_attribute("id") == "thm-1"  # the anchor references point at
    assert "reached at a time" in box.inner_text()
    assert page.outside == []


def test_reference_from_another_chapter_links_to_theorem_1(theorem_page):
    page, text = theorem_page
    assert "Theorem 1" in text
    target = page.locator("div.proof.theorem#thm-1")
    target.wait_for(state="visible", timeout=60_000)
    assert target.locator("p.admonition-title").inner_text().startswith("Theorem 1")
    assert page.outside == []


def test_properties_keep_the_paper_numbers_and_property_5_has_a_proof(
    offline_page, built_html, book_url
):
    with _open(offline_page, built_html, book_url, "book/05_closed_chain.html") as page:
        titles = page.locator("div.proof.property p.admonition-title").all_inner_texts()
        assert [t.split(" (")[0] for t in titles] == ["Property 4", "Property 5", "Property 6"]
        proof = page.locator("div.proof:has-text('of Property 5')")
        assert proof.count() >= 1
        assert page.outside == []
