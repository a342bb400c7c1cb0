"""Light pages: no page of the built book transfers more than :data:`MAX_BYTES` with everything it
loads (its HTML, scripts, styles, fonts, images and the widget manager's modules, as the browser
loaded them in the visit of tests/browser/book_visits.py), and the ipywidgets manager is loaded
only by the pages that show a widget."""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.browser

MAX_BYTES = 8_000_000
#: The widget manager and RequireJS, which it needs.
MANAGER = ("_static/html-manager/dist/embed-amd.js", "_static/requirejs/require.js")


def test_no_page_transfers_more_than_8_mb(page_visits):
    weights = {page: v.weight for page, v in page_visits.items()}
    heaviest = max(weights, key=weights.get)
    print(f"heaviest page: {heaviest}, {weights[heaviest] / 1e6:.2f} MB")
    assert all(w > 0 for w in weights.values()), [p for p, w in weights.items() if not w]
    over = {
        page: {
            "MB": round(w / 1e6, 2),
            "loads": sorted(page_visits[page].loads.items(), key=lambda kv: -kv[1]),
        }
        for page, w in weights.items()
        if w > MAX_BYTES
    }
    assert not over, over


def test_the_widget_manager_loads_only_where_a_widget_is_shown(page_visits):
    with_widgets = {p for p, v in page_visits.items() if v.widgets}
    loading = {p for p, v in page_visits.items() if any(m in v.loads for m in MANAGER)}
    assert with_widgets, "no page shows a widget: the check would be empty"
    assert loading == with_widgets, {
        "loads the manager, shows no widget": sorted(loading - with_widgets),
        "shows a widget, no manager": sorted(with_widgets - loading),
    }
