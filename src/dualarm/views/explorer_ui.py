"""What the explorers' widgets share: sliders with the paper's value marked beside them, the
status line, images with alt text, and the released-only explorer itself.

* :func:`slider_widget` makes the ipywidgets slider of a :class:`~dualarm.views.sliders.SliderSpec`
  (released-only, log or linear), :func:`slider_row` puts a mark beside it ("paper: 2000",
  :func:`dualarm.views.sliders.slider_mark`); both shrink with a narrow page.
* :func:`status_html` is the line above a figure: a check mark or a cross (not colour alone),
  in the theme's own success and danger colours, so that it reads in light and dark mode, in
  the book and in JupyterLab.
* :func:`image_html` is an ``<img>`` of a PNG with its alt text (an ipywidgets ``Image`` has
  none), :func:`panel` a precomputed panel: the status line above the image.
* :class:`SliderExplorer` is the part both live explorers share (:mod:`dualarm.views.gain_explorer`,
  :mod:`dualarm.views.reaching_explorer`):
  released-only sliders, a status line, one figure replaced in place, a reset button. Its
  controls carry the class ``dualarm-live-only``: every change re-runs Python, so the static
  book greys them out and makes them inert (``static-book.js``, written by
  ``tools/vendor_assets.py``), while the figure stays what it is (a chart drawn in the browser
  keeps its zoom and its legend).
"""

from __future__ import annotations

import base64
import html
from typing import Generic, TypeVar

import ipywidgets as w

from dualarm.base import validate as _validate
from dualarm.sim.scenario import Scenario
from dualarm.views.png_dashboards import palette_png
from dualarm.views.sliders import SliderSpec, slider_mark

__all__ = [
    "MAX_PANELS",
    "full_width",
    "LIVE_ONLY",
    "slider_widget",
    "slider_row",
    "slider_rows",
    "reset_button",
    "status_html",
    "image_html",
    "panel",
    "check_base_scenario",
    "check_run",
    "check_grid_size",
    "grid_values",
    "SliderExplorer",
]

#: Most panels a precomputed grid holds (each is one simulation and one figure).
MAX_PANELS = 64

#: The class of the controls that need a kernel (the static book greys them out).
LIVE_ONLY = "dualarm-live-only"


def full_width(**layout) -> w.Layout:
    """A layout as wide as its box and no wider: width 100%, no horizontal margin (a widget's
    default margin would push a full-width widget past its box), allowed to shrink; ``layout``
    adds to it (e.g. ``max_width``)."""
    return w.Layout(width="100%", min_width="0", margin="2px 0", **layout)


#: Width of a slider's description, and the widest a slider grows (it shrinks on a narrow page).
_DESCRIPTION_WIDTH = "11em"
_SLIDER_MAX_WIDTH = "28em"


def slider_widget(spec: SliderSpec, value: float, continuous_update: bool = False):
    """The ipywidgets slider of ``spec`` at ``value`` (clipped to its range).

    A ``FloatLogSlider`` (base 10) for ``spec.scale == "log"``, else a ``FloatSlider``;
    released-only unless ``continuous_update``. Full width up to 28em, so that it fits a
    narrow page.
    """
    common = {
        "description": spec.label,
        "continuous_update": continuous_update,
        "readout_format": spec.fmt,
        "style": {"description_width": _DESCRIPTION_WIDTH},
        "layout": full_width(max_width=_SLIDER_MAX_WIDTH),
    }
    if spec.scale == "log":
        lo, hi = 10.0**spec.lo, 10.0**spec.hi
        return w.FloatLogSlider(
            value=min(max(value, lo), hi),
            base=10.0,
            min=spec.lo,
            max=spec.hi,
            step=spec.step,
            **common,
        )
    return w.FloatSlider(
        value=min(max(value, spec.lo), spec.hi), min=spec.lo, max=spec.hi, step=spec.step, **common
    )


def slider_row(slider: w.Widget, mark: str) -> w.Box:
    """``slider`` with ``mark`` (e.g. "paper: 2000") beside it; the mark goes below the slider
    when the row is too narrow for both."""
    label = w.HTML(
        f'<span class="dualarm-paper-mark" style="opacity:.8;font-size:90%">'
        f"{html.escape(mark, quote=False)}</span>",
        layout=w.Layout(margin="0 0 0 .5em", flex="0 0 auto"),
    )
    row = w.HBox(
        [slider, label],
        layout=full_width(flex_flow="row wrap", align_items="center"),
    )
    row.add_class("dualarm-slider-row")
    return row


def slider_rows(sliders: dict, specs: dict, paper: dict) -> list[w.Box]:
    """A :func:`slider_row` per slider of ``sliders`` (key -> widget), each marked with
    :func:`~dualarm.views.sliders.slider_mark` of ``specs`` and ``paper``."""
    return [slider_row(s, slider_mark(k, specs, paper)) for k, s in sliders.items()]


def reset_button(to_paper: bool) -> w.Button:
    """The reset button of an explorer; its label says whether the start values are the
    paper's (``to_paper``)."""
    to = "the paper's values" if to_paper else "the start values"
    return w.Button(description=f"back to {to}", layout=w.Layout(width="16em", max_width="100%"))


def status_html(message: str, ok: bool) -> str:
    """The status line: "✓ ok:" or "✗ failed:" and ``message``, coloured with the theme's
    success or danger colour (pydata-sphinx-theme's in the book, JupyterLab's in the lab)."""
    if ok:
        color, mark = "var(--pst-color-success, var(--jp-success-color1, #006400))", "✓ ok:"
    else:
        color, mark = "var(--pst-color-danger, var(--jp-error-color1, #B22222))", "✗ failed:"
    return (
        f'<span class="dualarm-status-line" style="color:{color}">{mark} '
        f"{html.escape(message)}</span>"
    )


def image_html(png: bytes, alt: str, max_width: str = "900px") -> str:
    """An ``<img>`` of the PNG ``png`` with the alt text ``alt``, as wide as its box allows."""
    src = "data:image/png;base64," + base64.b64encode(png).decode()
    return (
        f'<img class="widget-image" src="{src}" alt="{html.escape(alt, quote=True)}" '
        f'style="width:100%;max-width:{max_width};height:auto;box-sizing:border-box">'
    )


def panel(message: str, ok: bool, png: bytes, alt: str, max_width: str = "900px") -> w.VBox:
    """One precomputed panel: the status line above the figure, whose alt text is ``alt``
    followed by the status line. The page stores the figure as
    :func:`~dualarm.views.png_dashboards.palette_png` makes it."""
    msg = w.HTML(status_html(message, ok))
    img = w.HTML(
        image_html(palette_png(png), f"{alt}. {message}", max_width),
        layout=full_width(max_width=max_width),
    )
    msg.layout = full_width()
    return w.VBox([msg, img], layout=full_width())


def check_base_scenario(scenario, name: str = "base_scenario") -> None:
    """``scenario`` is a dualarm Scenario or None (TypeError naming ``name`` otherwise)."""
    if scenario is not None and not isinstance(scenario, Scenario):
        raise TypeError(f"{name} must be a dualarm Scenario or None, got {type(scenario).__name__}")


def check_run(run) -> None:
    """``run`` (simulate at construction) is True or False (TypeError otherwise)."""
    if not isinstance(run, bool):
        raise TypeError(f"run must be True or False, got {run!r}")


def check_grid_size(name: str, *grids) -> None:
    """Each grid a sequence (not a string), the panels at most :data:`MAX_PANELS`."""
    n = 1
    for grid in grids:
        if isinstance(grid, (str, bytes)) or not hasattr(grid, "__len__"):
            raise TypeError(f"{name} must be a sequence of real numbers, got {grid!r}")
        n *= len(grid)
    if n > MAX_PANELS:
        raise ValueError(f"{name}: {n} panels, allowed range 1 .. {MAX_PANELS} (MAX_PANELS)")


def grid_values(grid, name: str, positive: bool = False) -> list[float]:
    """The values of a grid axis, checked: at least one finite real number (in (0, inf) when
    ``positive``); TypeError or ValueError naming ``name`` otherwise."""
    if isinstance(grid, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of real numbers, got {grid!r}")
    try:
        vals = list(grid)
    except TypeError:
        raise TypeError(f"{name} must be a sequence of real numbers, got {grid!r}") from None
    if not vals:
        raise ValueError(f"{name} must hold at least one value")
    kw = {"lo": 0.0, "lo_open": True, "hi_open": True} if positive else {}
    return [_validate.real(v, name, **kw) for v in vals]


#: What one explorer update produces.
_Out = TypeVar("_Out")


class SliderExplorer(w.VBox, Generic[_Out]):
    """Released-only sliders, a status line, one figure replaced in place, a reset button.

    A subclass passes its sliders and their start values, lays out its controls
    (:meth:`controls`), says what an update computes (:meth:`compute`) and how a set of values
    is checked before the sliders move (:meth:`check`).

    Attributes
    ----------
    base_scenario : Scenario
        The scenario the sliders vary.
    start_values : dict
        The sliders' start values (those of ``base_scenario``); :meth:`reset` returns to them.
    sliders : dict
        Slider key -> ipywidgets slider.
    image : ipywidgets widget
        The figure: an ``HTML`` widget holding an ``<img>`` with alt text, replaced in place on
        every update, or a widget that draws in the browser.
    status : ipywidgets.HTML
        The status line of the last update (class ``dualarm-status``).
    reset_button : ipywidgets.Button
    last : the explorer's update output, or None
    """

    def __init__(
        self,
        base_scenario: Scenario,
        start_values: dict,
        sliders: dict,
        reset_button: w.Button,
        image_max_width: str,
        css_class: str,
        run: bool,
        image: w.DOMWidget | None = None,
    ):
        self.base_scenario = base_scenario
        self.start_values = dict(start_values)
        self.sliders = sliders
        self._image_max_width = image_max_width
        layout = full_width(max_width=image_max_width)
        self.image = w.HTML(layout=layout) if image is None else image
        self.status = w.HTML(value="<i>not run yet</i>", layout=full_width())
        self.status.add_class("dualarm-status")
        self.reset_button = reset_button
        self.last: _Out | None = None
        self._hold = False
        for s in self.sliders.values():
            s.observe(self._on_change, names="value")
        self.reset_button.on_click(lambda _b: self.reset())
        controls = self.controls()
        controls.add_class(LIVE_ONLY)
        super().__init__([controls, self.status, self.image], layout=full_width())
        self.add_class(css_class)
        if run:
            self.update()

    def controls(self) -> w.Box:
        """The sliders and the reset button, laid out."""
        raise NotImplementedError

    def compute(self, values: dict) -> _Out:
        """One update's output for the slider ``values``."""
        raise NotImplementedError

    def check(self, values: dict) -> None:
        """Raise for ``values`` that :meth:`set_values` must refuse (default: accept all)."""

    def alt(self, out: _Out) -> str:
        """The alt text of the figure of ``out`` (default: its message)."""
        return out.message

    def values(self) -> dict:
        """The current slider values.

        Returns
        -------
        dict
            Slider key -> value (float).
        """
        return {k: float(s.value) for k, s in self.sliders.items()}

    def set_values(self, values: dict, update: bool = True) -> _Out | None:
        """Move several sliders at once, then run one update (as a release would).

        Parameters
        ----------
        values : dict
            Slider key -> new value; the other sliders stay.
        update : bool
            Run the update (False: only move the sliders).

        Returns
        -------
        The update's output (the explorer's kind), or None when ``update`` is False.
        """
        self.check(values)
        self._hold = True
        try:
            for k, v in values.items():
                self.sliders[k].value = v
        finally:
            self._hold = False
        return self.update() if update else None

    def reset(self) -> _Out | None:
        """Every slider back to :attr:`start_values`, then one update."""
        return self.set_values(self.start_values)

    def _on_change(self, _change) -> None:
        if not self._hold:
            self.update()

    def update(self) -> _Out:
        """Re-simulate with the slider values and redraw in place; the output is also kept in
        ``last``."""
        self.status.value = "<i>simulating…</i>"
        out = self.compute(self.values())
        self.show_output(out)
        return out

    def show_output(self, out: _Out) -> None:
        """Keep ``out`` as ``last`` and show it: the figure (a PNG) and the status line."""
        self.last = out
        if out.png:
            self.image.value = image_html(out.png, self.alt(out), self._image_max_width)
        self.status.value = (
            f"{status_html(out.message, out.ok)} <small>({out.elapsed:.2f} s)</small>"
        )
