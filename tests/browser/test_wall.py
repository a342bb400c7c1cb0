"""Browser test of the transfer chapter's built page (book/14_wall_transfer.md), offline.

The explorer (:func:`dualarm.views.wall_explorer.wall_static_explorer`) simulates in the
reader's browser: its six sliders are shown (the precomputed lattice's four and the kernel's
ipywidget, which needs a Python kernel, are hidden), none is disabled or inert, and a release
re-simulates in the page's Web Worker and redraws the panels with the run at that value (every
slider is moved, and the panels checked against Python, on a ``file://`` page of the same
fragment in tests/unit/views/wall_explorer/test_live.py); no request leaves 127.0.0.1.
The page comes from the session's book build (``built_html`` and
``book_url`` in tests/schedule.py).
"""

from __future__ import annotations

import pytest

pytestmark = [pytest.mark.book, pytest.mark.browser]

PAGE = "book/14_wall_transfer.html"


@pytest.fixture(scope="module")
def page(module_page, built_html):
    """The chapter page, offline (tests/browser/conftest.py), loaded once for this module's
    tests: the explorer's sliders are moved by one, which the other (the kernel's hidden
    sliders) does not read."""
    assert (built_html / PAGE).exists(), f"the book build has no {PAGE}"
    return module_page(PAGE)


def _wait_text(page, element, text: str) -> None:
    page.wait_for_function(
        "([el, t]) => el.innerText.includes(t)",
        arg=[element.element_handle(), text],
        timeout=10_000,
    )


def test_explorer_simulates_in_the_browser_at_every_slider(page):
    root = page.locator(".dualarm-wall-explorer")
    root.wait_for(state="visible", timeout=30_000)
    page.wait_for_function(
        "el => el.dataset.live === '1' && el.dataset.shown", arg=root.element_handle(),
        timeout=60_000,
    )  # fmt: skip
    assert root.locator("canvas").count() >= 4  # the four uPlot charts
    assert not root.locator(".dwe-lattice").is_visible()
    sliders = root.locator(".dwe-live-controls input[type=range]")
    assert sliders.count() == 6
    assert (
        page.locator(".dualarm-wall-explorer [inert], .dualarm-wall-explorer [disabled]").count()
        == 0
    )
    status = root.locator(".dualarm-status")
    _wait_text(page, status, "K_f = 0.3 1/kg")
    for i in range(6):
        slider = sliders.nth(i)
        assert slider.is_visible() and slider.is_enabled()
        slider.focus()
        page.keyboard.press("ArrowRight")
        key = slider.get_attribute("data-key")
        value = float(slider.input_value())
        page.wait_for_function(
            "([el, k, v]) => el.dataset.shown && JSON.parse(el.dataset.shown)[k] === v",
            arg=[root.element_handle(), key, value], timeout=60_000,
        )  # fmt: skip
    slider = sliders.first
    slider.focus()
    page.keyboard.press("End")  # K_f = 3.5, far beyond the predicted limit
    _wait_text(page, status, "K_f = 3.5 1/kg")
    assert "STOPPED" in status.inner_text() and "leave the wall" in status.inner_text()
    assert page.outside == []


def test_kernel_sliders_are_hidden_beside_the_browsers(page):
    # the ipywidget (which needs a Python kernel) is rendered by the widget manager, not shown
    live = page.locator(".dualarm-wall-live").first
    live.wait_for(state="attached", timeout=60_000)
    page.locator(".dualarm-wall-explorer[data-live='1']").wait_for(timeout=60_000)
    assert not live.is_visible()
