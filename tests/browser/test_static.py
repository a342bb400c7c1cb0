"""Browser tests of the static book's controls, offline (every request outside 127.0.0.1 fails).

* The static explorer of chapter 8 (:mod:`dualarm.views.static_explorer`): its hooks, its
  status line, the redraw time of a slider step, the page's weight, and that it works from
  ``file://``.
* No dead control that looks alive: on every page of the built book, every *enabled* widget
  or explorer control changes what the reader sees (what is in scope, and what "sees" means:
  tests/browser/book_visits.py, which visits each page once for this test and
  tests/browser/test_offline.py).
* The kernel-only widgets (class ``dualarm-live-only``) of the problem, reaching-time and
  simulation chapters are not shown: the problem chapter's pose slider is drawn in the browser
  instead, at every value, and the reaching and the gain explorer have browser twins in their
  place, every control enabled, with a note above that says the run happens in the reader's
  browser.
* The precomputed K_f panels state different force numbers for different K_f.

The pages come from the session's book build (``built_html``, ``book_url`` in tests/schedule.py).
The tests of the reaching chapter's page share one load of it, and so do those of the simulation
chapter's (``module_page``, tests/browser/conftest.py): each test moves the controls of its own
explorer or grid only, and the others read other parts of the page.
"""

from __future__ import annotations

import statistics

import pytest

pytestmark = [pytest.mark.book, pytest.mark.browser]

EXPLORER_PAGE = "book/08_reaching_time.html"
SIMULATION_PAGE = "book/09_simulation.html"
POSE_PAGE = "book/01_problem.html"
#: The pages whose kernel explorers have a twin run in the browser, and the kernel explorer's root.
BROWSER_PAGES = {
    "book/08_reaching_time.html": ".dualarm-reaching-explorer",
    SIMULATION_PAGE: ".dualarm-explorer",
}
MAX_PAGE_BYTES = 10_000_000
REDRAW_CEILING_MS = 1000.0  # the budget is 100 ms; a generous ceiling for a loaded machine
FRAME_CEILING_MS = 5000.0  # to the next animation frame: set by the compositor's load


def _wait_explorer(page):
    root = page.locator(".dualarm-static-explorer").first
    root.wait_for(state="visible", timeout=60_000)
    page.wait_for_function(
        "el => el.querySelector('.dualarm-status').innerText.includes('t_max')",
        arg=root.element_handle(),
        timeout=30_000,
    )
    return root


def _status(root) -> str:
    return root.locator(".dualarm-status").inner_text()


def test_static_explorer_hooks_status_and_switch_latency(module_page, built_html):
    assert (built_html / EXPLORER_PAGE).exists()
    page = module_page(EXPLORER_PAGE)
    root = _wait_explorer(page)
    sliders = root.locator('input[type="range"]')
    labels = [sliders.nth(i).get_attribute("aria-label") for i in range(sliders.count())]
    assert [lab[0] for lab in labels] == ["R", "ε", "Δ"], labels
    for i in range(3):
        assert int(sliders.nth(i).get_attribute("max")) >= 4  # at least 5 values each
    first = _status(root)
    # the sliders start at the paper's values, and the line says so
    for words in (
        "R × 1 (the paper's; λ_min(R) = 1000)",
        "ε = 1 (the paper's),",
        "Δ × 1 (the paper's):",
        "max |e_x|",
        "max |f_n − f_nd|",
        "time to enter the layer",
    ):
        assert words in first, (words, first)
    assert "t_max (26)" in first
    # Steps of the eps slider, each timed from the input event to the redrawn canvases
    # (the uPlot commit runs in a microtask) and to the next animation frame.
    times = page.evaluate(
        """async (root) => {
          const inp = root.querySelectorAll('input[type="range"]')[1];
          const out = [];
          for (let k = 0; k < 12; k++) {
            inp.value = String((k + 2) % 5);
            const t0 = performance.now();
            inp.dispatchEvent(new Event('input', {bubbles: true}));
            await Promise.resolve();
            await new Promise(r => setTimeout(r, 0));
            const t1 = performance.now();
            await new Promise(r => requestAnimationFrame(() => r()));
            out.push([t1 - t0, performance.now() - t0]);
            await new Promise(r => setTimeout(r, 30));
          }
          return out;
        }""",
        root.element_handle(),
    )
    redraw = statistics.median(t[0] for t in times)
    frame = statistics.median(t[1] for t in times)
    print(
        f"\nstatic explorer, slider step: redrawn in {redraw:.1f} ms (median of 12, "
        f"max {max(t[0] for t in times):.1f}); input to next animation frame "
        f"{frame:.1f} ms (median)"
    )
    assert redraw <= REDRAW_CEILING_MS
    assert frame <= FRAME_CEILING_MS
    last = _status(root)
    assert last != first and "ε = 100 (paper: 1)," in last  # the last: index 13 % 5 = 3
    assert page.outside == []


def test_static_explorer_page_weight(module_page, built_html):
    page = module_page(EXPLORER_PAGE)
    _wait_explorer(page)
    page.wait_for_load_state("networkidle")
    sizes = page.evaluate(
        """() => {
          const nav = performance.getEntriesByType('navigation')[0];
          const res = performance.getEntriesByType('resource');
          const own = res.filter(r => !new URL(r.name).pathname.includes('/_static/'));
          const sum = (xs) => xs.reduce((a, r) => a + r.decodedBodySize, 0);
          return [nav.decodedBodySize, sum(own), sum(res)];
        }"""
    )
    html_bytes = (built_html / EXPLORER_PAGE).stat().st_size
    own, total = sizes[0] + sizes[1], sizes[0] + sizes[2]
    print(
        f"\npage {EXPLORER_PAGE}: HTML {html_bytes / 1e6:.2f} MB, with its own images "
        f"{own / 1e6:.2f} MB; with the book's shared _static assets (MathJax, widget manager, "
        f"fonts; cached across pages) {total / 1e6:.2f} MB"
    )
    assert sizes[0] == html_bytes
    assert own <= MAX_PAGE_BYTES


def test_static_explorer_works_from_file_url(offline_page, built_html):
    url = (built_html / EXPLORER_PAGE).resolve().as_uri()
    with offline_page(url) as page:
        root = _wait_explorer(page)
        before = _status(root)
        delta = root.locator('input[aria-label^="Δ"]')
        delta.focus()
        page.keyboard.press("ArrowRight")  # Delta x 1 -> x 2
        page.wait_for_function(
            "([el, old]) => el.querySelector('.dualarm-status').innerText !== old",
            arg=[root.element_handle(), before],
            timeout=10_000,
        )
        assert "Δ × 2" in _status(root)
        assert page.outside == []


# --- no dead control that looks alive -------------------------------------------------------


def test_every_enabled_control_changes_what_the_reader_sees(page_visits):
    assert "book/09_simulation.html" in page_visits and len(page_visits) > 10
    checked = [(rel, c) for rel, v in page_visits.items() for c in v.controls]
    dead = [(rel, c.index, c.tag) for rel, c in checked if not c.changed]
    pages = len({rel for rel, _ in checked})
    n = len(page_visits)
    print(f"\n{len(checked)} enabled controls on {pages} of {n} pages, {len(dead)} dead")
    assert len(checked) >= 5  # the static grids and the static explorer
    assert dead == []


def test_browser_twins_replace_the_kernel_explorers(module_page):
    """On the pages of the reaching and the gain explorer the browser twin runs (its first run
    drawn), no control of it is disabled or inert, the kernel's explorer is not shown, and the
    note above says that the run happens in the reader's browser."""
    for rel, kernel in BROWSER_PAGES.items():
        page = module_page(rel)
        page.wait_for_function(
            "() => { const r = document.querySelector('.dualarm-browser-explorer');"
            " return r && !r.hidden && r.dataset.revision; }",
            timeout=120_000,
        )
        page.locator(kernel).first.wait_for(state="attached", timeout=60_000)
        facts = page.evaluate(
            """(kernel) => {
              const twin = document.querySelector('.dualarm-browser-explorer');
              const ctl = [...twin.querySelectorAll('input, button')];
              const note = twin.closest('.cell').previousElementSibling;
              return {controls: ctl.length,
                      off: ctl.filter(c => c.disabled || c.closest('[inert]')).length,
                      kernelShown: document.querySelector(kernel).offsetParent !== null,
                      status: twin.querySelector('.dualarm-status').innerText,
                      note: note ? note.innerText : ''};
            }""",
            kernel,
        )
        assert facts["controls"] >= 4 and facts["off"] == 0, (rel, facts)
        assert not facts["kernelShown"], (rel, facts)
        assert facts["status"].startswith("✓ ok: the paper's"), (rel, facts)
        assert "runs in your browser" in facts["note"], (rel, facts)
        assert page.outside == []


def test_pose_slider_draws_every_pose_in_the_browser(offline_page, built_html, book_url):
    """The problem chapter's pose slider acts in the static book: the browser's slider is
    shown, the ipywidget (which needs a kernel) is not, and every value of the slider draws
    both arms where the Python drawing puts them (the file:// test of the same HTML,
    tests/unit/views/test_pose_widget.py, checks each joint; here the hands and the object)."""
    from dualarm.views.pose_widget import X_RANGE, X_STEP
    from tests.unit.views.test_pose_widget import drawn_pose, python_pose

    with offline_page(f"{book_url.rstrip('/')}/{POSE_PAGE}") as page:
        root = page.locator(".dualarm-pose-browser")
        root.wait_for(state="visible", timeout=60_000)
        assert root.locator("[inert], [disabled]").count() == 0
        widget = page.locator(".dualarm-pose-slider").first  # rendered by the widget manager
        widget.wait_for(state="attached", timeout=60_000)
        assert not widget.is_visible()
        root.locator('input[type="range"]').focus()
        page.keyboard.press("End")
        for k in range(round((X_RANGE[1] - X_RANGE[0]) / X_STEP) + 1):
            if k:
                page.keyboard.press("ArrowLeft")
            x, arms, obj = drawn_pose(page)
            assert x == pytest.approx(X_RANGE[1] - k * X_STEP, abs=1e-9)
            py_arms, py_obj, _ = python_pose(x)
            assert abs(arms[:, 3] - py_arms[:, 3]).max() <= 2e-6
            assert abs(obj - py_obj[:2]).max() <= 2e-6
        assert page.outside == []


def test_gain_explorer_shows_its_build_time_dashboard(module_page):
    """The live explorer's dashboard (an anywidget drawn by uPlot) renders in the static book
    from the vendored anywidget front end: eight charts of the build-time run, no request out."""
    page = module_page(SIMULATION_PAGE)
    page.wait_for_function(
        "() => { const b = document.querySelector('.dualarm-explorer .dualarm-live-dashboard');"
        " return b && b.dataset.revision && b.querySelectorAll('canvas').length === 8; }",
        timeout=120_000,
    )
    board = page.locator(".dualarm-explorer .dualarm-live-dashboard").first
    title = board.locator(".dld-title").inner_text()
    assert title.startswith("Gain explorer (the paper's gains): completed"), title
    assert "Dashboard of one closed-loop run" in board.get_attribute("aria-label")
    assert page.outside == []


def test_kf_panels_state_their_own_force_numbers(module_page):
    page = module_page(SIMULATION_PAGE)
    grid = page.locator(".dualarm-static-grid").first
    grid.wait_for(state="visible", timeout=60_000)
    handle = grid.locator(".noUi-handle").first
    lines = []
    for step in range(4):  # K_f = 0.02 (the paper's, shown first), 0.045, 0.05, 0.2
        if step:
            handle.focus()
            page.keyboard.press("ArrowRight")
            page.wait_for_timeout(300)
        shown = grid.locator(".dualarm-status-line").filter(visible=True)
        lines.append(" ".join(t for t in shown.all_inner_texts() if t.strip()))
    assert lines[0].startswith("✓ ok: the paper's R_f"), lines
    assert all("max |f_n − f_nd| =" in line for line in lines), lines
    assert len(set(lines)) == 4, lines
    assert page.outside == []
