"""The gain explorer: sliders for the VSC gains of (22)-(25), a re-simulation on release.

:func:`gain_explorer` returns an ipywidgets UI (a :class:`GainExplorer`, itself a ``VBox``).
Every slider has ``continuous_update=False``: releasing it re-runs :func:`dualarm.simulate`
and redraws one dashboard figure in place (one ``Image`` widget whose PNG is replaced, so no
pile of figures), with a status line saying whether the run diverged and why, the reaching-time
bound t_max of (26) and the measured reaching time. A button puts every slider back to the
paper's values.

The work is done by plain functions of the slider values, testable without a kernel:

* :func:`scenario_from_values` (values -> :class:`~dualarm.scenario.Scenario`),
* :func:`explorer_update` (values -> :class:`ExplorerOutput`: the scenario, the
  :class:`~dualarm.simulate.SimResult`, the figure and its PNG, the message, t_max, the
  measured reaching time). It never raises for a bad setting: an invalid value or a diverging
  run gives ``ok = False`` and a message.

The slider values (keys of :data:`SLIDERS`): ``R_f`` and ``R_p`` (the force and motion blocks
of R = diag(R_f I_4, R_p I_2), log scale), ``eps``, ``Delta_f_scale`` and ``Delta_p_scale``
(factors on the base scenario's boundary layer Delta, force and motion blocks: the paper's
Delta is not uniform within a block), ``Kf`` (all four), ``Kp`` (both), ``Ts`` (s), ``dx``
(m) and ``dtheta`` (rad) of the initial error, and ``t_final`` (s).

Without a kernel (the static HTML book) a slider cannot re-simulate. :func:`static_grid`
precomputes a few runs along one slider and switches between their dashboards with a
front-end link (``jslink``), which the static page keeps working.
"""

from __future__ import annotations

import html
import io
import math
import time
from dataclasses import dataclass, field, replace

import ipywidgets as w
import numpy as np
from matplotlib.figure import Figure

from dualarm import style
from dualarm.bounds import measured_reaching_time, reaching_time_bound
from dualarm.scenario import Scenario, paper_scenario
from dualarm.simulate import SimResult, simulate

__all__ = [
    "SLIDERS",
    "SliderSpec",
    "ExplorerOutput",
    "GainExplorer",
    "base_values",
    "scenario_from_values",
    "explorer_update",
    "dashboard",
    "gain_explorer",
    "StaticGrid",
    "static_grid",
]


@dataclass(frozen=True)
class SliderSpec:
    """One slider: its label, range and scale ("log": FloatLogSlider with base 10)."""

    label: str
    lo: float
    hi: float
    step: float
    scale: str = "linear"
    fmt: str = ".3g"


#: The sliders, by value key. For "log" sliders lo, hi and step are exponents of 10.
SLIDERS: dict[str, SliderSpec] = {
    "R_f": SliderSpec("R force block", 1.0, 4.0, 0.05, "log", ".4g"),
    "R_p": SliderSpec("R motion block", 1.0, 4.0, 0.05, "log", ".4g"),
    "eps": SliderSpec("ε", -1.0, 2.0, 0.05, "log"),
    "Delta_f_scale": SliderSpec("Δ force × base", -1.0, 1.0, 0.05, "log"),
    "Delta_p_scale": SliderSpec("Δ motion × base", -1.0, 1.0, 0.05, "log"),
    "Kf": SliderSpec("K_f [1/kg]", -3.0, 0.0, 0.05, "log"),
    "Kp": SliderSpec("K_p [1/s]", 1.0, 50.0, 0.5),
    "Ts": SliderSpec("Ts [s]", 0.0005, 0.005, 0.00025, fmt=".5f"),
    "dx": SliderSpec("x(0) − x_d(0) [m]", -0.15, 0.15, 0.005),
    "dtheta": SliderSpec("θ(0) − θ_d(0) [rad]", -0.2, 0.2, 0.005),
    "t_final": SliderSpec("t_final [s]", 0.5, 8.0, 0.5),
}


def base_values(scenario: Scenario | None = None, t_final: float = 8.0) -> dict:
    """The slider values that reproduce ``scenario`` (default: the paper's) on [0, t_final].

    R and K_f, K_p are taken from the first entry of each block (the paper's are uniform within
    a block); the Delta factors are 1.
    """
    sc = paper_scenario() if scenario is None else scenario
    g = sc.gains
    r = np.diag(g.R_matrix)
    return {
        "R_f": float(r[0]),
        "R_p": float(r[4]),
        "eps": float(g.eps),
        "Delta_f_scale": 1.0,
        "Delta_p_scale": 1.0,
        "Kf": float(g.Kf_vector[0]),
        "Kp": float(g.Kp_vector[0]),
        "Ts": float(sc.Ts),
        "dx": float(sc.initial_error[0]),
        "dtheta": float(sc.initial_error[1]),
        "t_final": float(t_final),
    }


def scenario_from_values(values: dict, base: Scenario | None = None) -> Scenario:
    """The scenario the slider ``values`` describe, on top of ``base`` (default: the paper's).

    Missing keys keep the base scenario's value. R = diag(R_f x4, R_p x2), Kf and Kp fill their
    blocks, Delta = base Delta times the block factor. Raises ``ValueError`` (naming the
    parameter) for an invalid setting, as :class:`~dualarm.scenario.Scenario` does.
    """
    base = paper_scenario() if base is None else base
    unknown = set(values) - set(SLIDERS)
    if unknown:
        raise ValueError(f"unknown explorer values {sorted(unknown)}; known: {list(SLIDERS)}")
    v = {**base_values(base), **values}
    g = base.gains
    delta = g.Delta_vector.copy()
    delta[:4] *= v["Delta_f_scale"]
    delta[4:] *= v["Delta_p_scale"]
    gains = replace(
        g,
        R=(float(v["R_f"]),) * 4 + (float(v["R_p"]),) * 2,
        eps=float(v["eps"]),
        Delta=tuple(float(d) for d in delta),
        Kf=(float(v["Kf"]),) * 4,
        Kp=(float(v["Kp"]),) * 2,
    )
    return replace(
        base,
        gains=gains,
        Ts=float(v["Ts"]),
        initial_error=(float(v["dx"]), float(v["dtheta"])),
    )


@dataclass
class ExplorerOutput:
    """What one explorer update produced.

    Attributes
    ----------
    values : dict
        The slider values used.
    scenario : Scenario or None
        None when the values were invalid.
    result : SimResult or None
    figure : matplotlib Figure or None
        The dashboard (:func:`dashboard`).
    png : bytes
        The figure as PNG (what the UI shows), empty without a figure.
    message : str
        One line for the reader: the run's outcome, t_max (26), the measured reaching time.
    ok : bool
        True when the values were valid and the run completed.
    t_max : float
        Reaching-time bound (26) for the initial error (nan when it could not be computed).
    t_reach : float
        Measured reaching time (first instant inside the boundary layer; inf if never).
    elapsed : float
        Wall time of the simulation and the drawing, s.
    """

    values: dict
    scenario: Scenario | None = None
    result: SimResult | None = None
    figure: Figure | None = None
    png: bytes = b""
    message: str = ""
    ok: bool = False
    t_max: float = math.nan
    t_reach: float = math.inf
    elapsed: float = 0.0
    timings: dict = field(default_factory=dict)


def _vlines(ax, t_max: float, t_reach: float) -> None:
    if math.isfinite(t_max):
        ax.axvline(t_max, color=style.ROLE["desired"], ls="-.", lw=1.0, label="$t_{max}$ (26)")
    if math.isfinite(t_reach) and t_reach > 0:
        ax.axvline(t_reach, color=style.OKABE_ITO["bluish_green"], lw=1.0, label="reached")


def _decimated(result: SimResult, step: int) -> SimResult:
    if step == 1:
        return result
    keep = {"t", "q", "qd", "p", "p_des", "f", "f_des", "s", "tau", "int_ef", "constraint_residual"}
    return replace(result, **{k: getattr(result, k)[::step] for k in keep})


def dashboard(result: SimResult, t_max: float = math.nan, t_reach: float = math.inf) -> Figure:
    """One figure with the quantities of Figs. 3-8 for the explorer (4 x 2 panels).

    Tracking errors e_x, e_theta with +-Delta_i/K_p,i (Fig. 3); internal force (Fig. 4); contact
    force f_n against f_nd (Fig. 5); switching functions s_i / Delta_i with the boundary layer
    +-1, t_max (26) and the measured reaching time (Fig. 6); the torques of both robots (Figs.
    7-8).
    """
    g = result.scenario.gains
    # At most ~2000 points per curve: the PNG looks the same and draws several times faster.
    step = max(1, len(result.t) // 2000)
    result = _decimated(result, step)
    t = result.t
    with style.context():
        fig = Figure(figsize=(10.0, 9.0), layout="constrained")
        ax = fig.subplots(4, 2, sharex=True)
        prec = g.Delta_vector[4:] / g.Kp_vector
        for k, (sc, lab) in enumerate(((1e3, "$e_x$ [mm]"), (1e3, r"$e_\theta$ [mrad]"))):
            a = ax[0, k]
            a.plot(t, result.e_p[:, k] * sc, color=style.ROLE["actual"])
            for sgn in (1, -1):
                a.axhline(sgn * prec[k] * sc, color=style.ROLE["bound"], ls="--", lw=1.0)
            a.set_ylabel(lab)
        a = ax[1, 0]
        for k, lab in enumerate((r"$f_{int,x}$ [N]", r"$f_{int,y}$ [N]", r"$m_{int,z}$ [N m]")):
            a.plot(t, result.f[:, k], label=lab, lw=1.2)
        a.set_ylabel("internal force")
        a.legend(loc="upper right", fontsize=8, ncols=3)
        a = ax[1, 1]
        a.plot(t, result.f[:, 3], color=style.ROLE["actual"], label="$f_n$")
        a.plot(
            t, result.f_des[:, 3], color=style.ROLE["desired"], ls="--", lw=1.2, label="$f_{nd}$"
        )
        a.set_ylabel("$f_n$ [N]")
        a.legend(loc="upper right", fontsize=8)
        sn = result.s / g.Delta_vector
        for col, idx, name in ((0, range(4), "f"), (1, range(4, 6), "p")):
            a = ax[2, col]
            for k in idx:
                a.plot(t, sn[:, k], lw=1.0, label=f"$s_{{{name},{k % 4 + 1}}}$")
            for sgn in (1, -1):
                a.axhline(sgn, color=style.ROLE["bound"], ls="--", lw=1.0)
            _vlines(a, t_max, t_reach)
            a.set_ylabel(rf"$s_{{{name},i}} / \Delta_i$")
            a.legend(loc="upper right", fontsize=7, ncols=3)
        for col in (0, 1):
            a = ax[3, col]
            for j in range(3):
                a.plot(t, result.tau[:, 3 * col + j], lw=1.0, label=rf"$\tau_{{{col + 1}{j + 1}}}$")
            a.set_ylabel(f"robot {col + 1} τ [N m]")
            a.set_xlabel("t [s]")
            a.legend(loc="upper right", fontsize=8, ncols=3)
        title = "completed" if result.success else result.message
        fig.suptitle(f"Gain explorer: {title}", fontsize=11)
    return fig


def _png(fig: Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=72)
    return buf.getvalue()


def explorer_update(
    values: dict, base_scenario: Scenario | None = None, *, draw: bool = True
) -> ExplorerOutput:
    """Re-simulate with exactly the slider ``values`` and redraw; never raises for bad values.

    Parameters
    ----------
    values : dict
        Slider values (keys of :data:`SLIDERS`; missing keys keep the base scenario's values).
    base_scenario : Scenario, optional
        Default: the paper's.
    draw : bool
        Draw the dashboard and its PNG (False: only simulate, e.g. in tests).

    Returns
    -------
    ExplorerOutput
    """
    t0 = time.perf_counter()
    base = paper_scenario() if base_scenario is None else base_scenario
    values = {**base_values(base), **dict(values)}
    out = ExplorerOutput(values=values)
    try:
        scenario = scenario_from_values(values, base)
        t_final = float(values["t_final"])
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final must be > 0, got {t_final!r}")
    except (ValueError, TypeError) as exc:
        out.message = f"invalid setting: {exc}"
        out.elapsed = time.perf_counter() - t0
        return out
    out.scenario = scenario
    try:
        out.t_max = float(reaching_time_bound(scenario).t_max)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        out.t_max = math.nan
    try:
        result = simulate(scenario, t_final)
    except Exception as exc:  # noqa: BLE001 - shown to the reader instead of raising
        out.message = f"the simulation failed: {type(exc).__name__}: {exc}"
        out.elapsed = time.perf_counter() - t0
        return out
    out.timings["simulate"] = time.perf_counter() - t0
    out.result = result
    out.ok = bool(result.success)
    out.t_reach = measured_reaching_time(result)
    head = "completed" if result.success else f"DIVERGED: {result.message}"
    reach = f"{out.t_reach:.3f} s" if math.isfinite(out.t_reach) else "not reached"
    e_max = np.abs(result.e_p[len(result.t) // 2 :]).max(axis=0) if result.success else None
    tail = (
        f"; max |e_x| = {e_max[0] * 1e3:.3g} mm, max |e_θ| = {e_max[1] * 1e3:.3g} mrad "
        "over the second half"
        if e_max is not None
        else ""
    )
    note = " (s(0) = 0: no reaching phase)" if out.t_max == 0.0 else ""
    out.message = (
        f"{head}; t_max (26) = {out.t_max:.3f} s{note}; measured reaching time {reach}{tail}"
    )
    if draw and len(result.t) > 1:
        out.figure = dashboard(result, out.t_max, out.t_reach)
        out.png = _png(out.figure)
    out.elapsed = time.perf_counter() - t0
    out.timings["total"] = out.elapsed
    return out


def _make_slider(key: str, value: float):
    spec = SLIDERS[key]
    common = {
        "description": spec.label,
        "continuous_update": False,
        "readout_format": spec.fmt,
        "style": {"description_width": "11em"},
        "layout": w.Layout(width="28em"),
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


class GainExplorer(w.VBox):
    """The explorer UI (an ipywidgets ``VBox``); see :func:`gain_explorer`.

    Attributes
    ----------
    sliders : dict[str, ipywidgets widget]
    image : ipywidgets.Image
        The dashboard, replaced in place on every update.
    status : ipywidgets.HTML
        The message of the last update.
    reset_button : ipywidgets.Button
    last : ExplorerOutput or None
    """

    def __init__(self, scenario: Scenario | None = None, t_final: float = 8.0, run: bool = True):
        self.base_scenario = paper_scenario() if scenario is None else scenario
        self.base = base_values(self.base_scenario, t_final)
        self.sliders = {k: _make_slider(k, v) for k, v in self.base.items()}
        self.image = w.Image(format="png", layout=w.Layout(width="100%", max_width="900px"))
        self.status = w.HTML(value="<i>not run yet</i>")
        self.reset_button = w.Button(
            description="back to the paper's values", layout=w.Layout(width="16em")
        )
        self.last: ExplorerOutput | None = None
        self._hold = False
        for s in self.sliders.values():
            s.observe(self._on_change, names="value")
        self.reset_button.on_click(lambda _b: self.reset())
        keys = list(self.sliders)
        half = (len(keys) + 1) // 2
        cols = w.HBox(
            [
                w.VBox([self.sliders[k] for k in keys[:half]]),
                w.VBox([self.sliders[k] for k in keys[half:]] + [self.reset_button]),
            ]
        )
        super().__init__([cols, self.status, self.image])
        self.add_class("dualarm-explorer")
        if run:
            self.update()

    def values(self) -> dict:
        """The current slider values."""
        return {k: float(s.value) for k, s in self.sliders.items()}

    def set_values(self, values: dict, update: bool = True) -> ExplorerOutput | None:
        """Move several sliders at once, then run one update (as a release would)."""
        self._hold = True
        try:
            for k, v in values.items():
                self.sliders[k].value = v
        finally:
            self._hold = False
        return self.update() if update else None

    def reset(self) -> ExplorerOutput | None:
        """Every slider back to the base (paper) values, then one update."""
        return self.set_values(self.base)

    def _on_change(self, _change) -> None:
        if not self._hold:
            self.update()

    def update(self) -> ExplorerOutput:
        """Re-simulate with the slider values and redraw in place."""
        self.status.value = "<i>simulating…</i>"
        out = explorer_update(self.values(), self.base_scenario)
        self.last = out
        if out.png:
            self.image.value = out.png
        color = "#006400" if out.ok else "#B22222"
        self.status.value = (
            f'<span style="color:{color}">{html.escape(out.message)}</span>'
            f" <small>({out.elapsed:.2f} s)</small>"
        )
        return out


def gain_explorer(
    scenario: Scenario | None = None, t_final: float = 8.0, run: bool = True
) -> GainExplorer:
    """An ipywidgets UI to vary the gains of ``scenario`` (default: the paper's) and re-simulate.

    Parameters
    ----------
    scenario : Scenario, optional
        The base scenario; the reset button returns to it.
    t_final : float
        Initial value of the t_final slider, s.
    run : bool
        Simulate and draw once at construction.

    Returns
    -------
    GainExplorer
        An ``ipywidgets.VBox``: display it (last line of a cell). Its ``last`` attribute holds
        the latest :class:`ExplorerOutput`.
    """
    return GainExplorer(scenario, t_final=t_final, run=run)


class StaticGrid(w.VBox):
    """Precomputed explorer panels along one slider; see :func:`static_grid`.

    Attributes
    ----------
    selector : ipywidgets.SelectionSlider
        Picks a value; its ``index`` is linked in the browser to ``stack.selected_index``.
    stack : ipywidgets.Stack
        One panel (message and dashboard image) per value.
    link : ipywidgets.Link
        The front-end link (works in the static HTML page, no kernel needed).
    outputs : list[ExplorerOutput]
    """

    def __init__(self, key: str, grid, base: Scenario | None, t_final: float):
        if key not in SLIDERS:
            raise ValueError(f"key must be one of {list(SLIDERS)}, got {key!r}")
        grid = [float(v) for v in grid]
        if not grid:
            raise ValueError("grid must hold at least one value")
        self.outputs = [explorer_update({key: v, "t_final": t_final}, base) for v in grid]
        panels = []
        for out in self.outputs:
            color = "#006400" if out.ok else "#B22222"
            msg = w.HTML(f'<span style="color:{color}">{html.escape(out.message)}</span>')
            img = w.Image(
                value=out.png, format="png", layout=w.Layout(width="100%", max_width="900px")
            )
            panels.append(w.VBox([msg, img]))
        self.stack = w.Stack(panels, selected_index=0)
        spec = SLIDERS[key]
        self.selector = w.SelectionSlider(
            options=[(format(v, spec.fmt), v) for v in grid],
            index=0,
            description=spec.label,
            continuous_update=True,
            style={"description_width": "11em"},
            layout=w.Layout(width="32em"),
        )
        self.link = w.jslink((self.selector, "index"), (self.stack, "selected_index"))
        super().__init__([self.selector, self.stack])
        self.add_class("dualarm-static-grid")


def static_grid(
    key: str, grid, base_scenario: Scenario | None = None, t_final: float = 8.0
) -> StaticGrid:
    """Precomputed runs along one slider ``key`` (values ``grid``), switched in the browser.

    Every other value stays at ``base_scenario``'s (default: the paper's). The switch is a
    front-end link, so it keeps working in the static HTML book, where no kernel can re-run a
    simulation; each panel shows the dashboard and the message of :func:`explorer_update`.
    """
    return StaticGrid(key, grid, base_scenario, t_final)
