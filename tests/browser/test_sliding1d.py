"""Browser test of the warm-up chapter's built page (book/02_sliding_mode_1d.md), offline.

The precomputed grids (:func:`dualarm.views.sliding1d_explorer.static_grid_1d`) switch between
their build-time runs with plain HTML range inputs, no kernel and no widget manager; the live
explorers run in the browser (:func:`dualarm.views.sliding1d_browser.browser_explorer_1d`):
every slider acts, the run drawn is the browser kernel's at its value (and Python's), and the
ipywidgets that need a kernel are hidden; no request leaves 127.0.0.1.
The page comes from the session's book build (``built_html`` and ``book_url`` in
tests/schedule.py).
"""

from __future__ import annotations

import pytest

pytestmark = [pytest.mark.book, pytest.mark.browser]

PAGE = "book/02_sliding_mode_1d.html"


@pytest.fixture(scope="module")
def page(module_page, built_html):
    """The chapter page, offline (tests/browser/conftest.py), loaded once for this module's
    tests: each moves the sliders of its own grid or explorer only."""
    assert (built_html / PAGE).exists(), f"the book build has no {PAGE}"
    # the page holds some forty precomputed PNG panels (about 1.4 MB): a slow load
    return module_page(PAGE)


def _wait_text(page, element, text: str) -> None:
    page.wait_for_function(
        "([el, t]) => el.innerText.includes(t)",
        arg=[element.element_handle(), text],
        timeout=10_000,
    )


def _shown_src(grid) -> str:
    return grid.locator(".dualarm-panel:not([hidden]) img").get_attribute("src")


def test_position_grid_switches_panels_without_kernel(page):
    grid = page.locator('.dualarm-sliding1d-grid[data-mode="position"]')
    grid.wait_for(state="visible", timeout=30_000)
    status = grid.locator(".dualarm-status")
    _wait_text(page, status, "λ = 5 1/s, η = 0.5 m/s², Δ = 0.05 m/s")
    assert grid.locator(".dualarm-panel:not([hidden])").count() == 1
    src0 = _shown_src(grid)
    slider = grid.locator('input[type="range"][aria-label^="λ"]')
    slider.focus()
    page.keyboard.press("ArrowRight")  # lambda 5 -> 20
    _wait_text(page, status, "λ = 20 1/s, η = 0.5 m/s², Δ = 0.05 m/s")
    assert _shown_src(grid) != src0
    assert grid.locator(".dualarm-panel:not([hidden])").count() == 1
    assert "20" in slider.locator("xpath=following-sibling::output").inner_text()
    assert page.outside == []


def test_force_grid_shows_the_lost_contact_beyond_the_limit(page):
    grid = page.locator('.dualarm-sliding1d-grid[data-mode="force"]')
    grid.wait_for(state="visible", timeout=30_000)
    status = grid.locator(".dualarm-status")
    _wait_text(page, status, "K_f = 0.3 1/kg")
    slider = grid.locator('input[type="range"][aria-label^="K_f"]')
    slider.focus()
    for _ in range(3):  # 0.3 -> 1 -> 1.9 -> 2.1
        page.keyboard.press("ArrowRight")
    _wait_text(page, status, "K_f = 2.1 1/kg")
    assert "lost contact" in status.inner_text()
    assert page.outside == []


def test_live_explorers_run_in_the_browser_at_every_slider(page):
    """Both live explorers are the browser's (shown, none of their controls inert), their
    ipywidgets hidden; every slider, moved, redraws the run at its value (the checks of the
    file:// test, tests/unit/views/test_sliding1d_browser.py), and the chapter's note above
    says where the run happens."""
    from tests.unit.views.test_sliding1d_browser import EXPLORERS, check_drawn, slider_values

    roots = page.locator(".dualarm-sliding1d-browser")
    roots.first.wait_for(state="visible", timeout=60_000)
    assert roots.count() == 2
    widgets = page.locator(".dualarm-sliding1d-live")
    widgets.first.wait_for(state="attached", timeout=60_000)
    assert not any(w.is_visible() for w in widgets.all())
    note = roots.first.evaluate(
        "el => { const c = el.closest('.cell'); const p = c && c.previousElementSibling;"
        " return p ? p.innerText : ''; }"
    )
    assert "run happens in your browser" in note
    moved = 0
    for mode, base in EXPLORERS.values():
        root = page.locator(f'.dualarm-sliding1d-browser[data-mode="{mode}"]')
        assert root.locator("[inert], [disabled]").count() == 0
        check_drawn(root, mode, base)
        for slider in root.locator('input[type="range"]').all():
            key = slider.get_attribute("data-key")
            before = slider_values(root)[key]
            slider.focus()
            page.keyboard.press("ArrowLeft" if before >= 0.5 * float(slider.get_attribute("max"))
                                else "ArrowRight")  # fmt: skip
            assert check_drawn(root, mode, base)[key] != before
            moved += 1
    assert moved == 8
    assert page.outside == []
