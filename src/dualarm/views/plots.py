"""The paper's figures from a :class:`~dualarm.sim.result.SimResult`: one function per figure.

Every function takes a result and returns a matplotlib Figure; with ``ax=`` it draws into the
given axes (of the shape the figure needs) instead of a new figure. Nothing is computed here
that the library does not already compute. Figures use :mod:`dualarm.views.style` (Okabe-Ito
colours, white face so they read on light and dark pages) and the paper's symbols with units.
Their titles say which variant they show: every gain (and the control period and initial
error) that differs from the paper's scenario is named (:func:`variant_label`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dualarm.sim.result import SimResult
from dualarm.sim.scenario import Scenario, paper_scenario
from dualarm.studies.bounds import ReachingBound, reaching_envelope
from dualarm.views import style

__all__ = [
    "fig3_tracking_error",
    "fig4_internal_force",
    "fig5_contact_force",
    "fig6_switching_functions",
    "fig7_torques_robot1",
    "fig8_torques_robot2",
    "torques",
    "reaching_phase",
    "precision_histogram",
    "variant_label",
]

S_LABELS = (
    r"$s_{f,1}$ ($f_{int,x}$)",
    r"$s_{f,2}$ ($f_{int,y}$)",
    r"$s_{f,3}$ ($m_{int,z}$)",
    r"$s_{f,4}$ ($f_n$)",
    r"$s_{p,1}$ ($x$)",
    r"$s_{p,2}$ ($\theta$)",
)


#: The gains' symbols in titles, by field of :class:`~dualarm.control.gains.Gains`.
_GAIN_SYMBOLS = {"R": "R", "eps": "ε", "Delta": "Δ", "Kf": "K_f", "Kp": "K_p"}


def _fmt_values(v) -> str:
    a = np.atleast_1d(np.asarray(v, dtype=float))
    if a.ndim == 2:
        a = np.diag(a) if np.allclose(a, np.diag(np.diag(a))) else a.ravel()
    a = a.ravel()
    if np.all(a == a[0]):
        return f"{a[0]:.4g}"
    runs = []  # equal neighbours as "value x count": R = (2000 x4, 1000 x2)
    for x in a:
        if runs and runs[-1][0] == x:
            runs[-1][1] += 1
        else:
            runs.append([x, 1])
    return "(" + ", ".join(f"{x:.4g}" + (f" ×{n}" if n > 1 else "") for x, n in runs) + ")"


def variant_label(scenario: Scenario) -> str:
    """The settings of ``scenario`` that differ from the paper's, for a figure title.

    Compares the gains of (22)-(25) (R, eps, Delta, K_f, K_p, the switching function), the
    control period h (``Ts``) and the initial error with :func:`dualarm.paper_scenario`. Returns ""
    when all of them are the paper's, otherwise e.g. ``"K_f = 0.045 (paper 0.02)"``; the
    paper gives no h (its law is continuous), so a changed h reads
    ``"h = 2 ms (book 1 ms)"``.
    """
    paper = paper_scenario()
    parts = []
    gains, paper_gains = scenario.gains, paper.gains
    for name, sym in _GAIN_SYMBOLS.items():
        mine, theirs = (
            np.asarray(getattr(gains, name), float),
            np.asarray(getattr(paper_gains, name), float),
        )
        if mine.shape != theirs.shape or not np.array_equal(mine, theirs):
            parts.append(f"{sym} = {_fmt_values(mine)} (paper {_fmt_values(theirs)})")
    if gains.switching != paper_gains.switching:
        parts.append(f"switching {gains.switching} (paper {paper_gains.switching})")
    if scenario.Ts != paper.Ts:
        # The paper's law is continuous: the control period h is the book's choice.
        parts.append(f"h = {scenario.Ts * 1e3:g} ms (book {paper.Ts * 1e3:g} ms)")
    err, perr = np.asarray(scenario.initial_error, float), np.asarray(paper.initial_error, float)
    if not np.array_equal(err, perr):
        parts.append(f"initial error (x, θ) = ({err[0]:g} m, {err[1]:g} rad)")
    return ", ".join(parts)


def _figure(nrows: int, ncols: int = 1, height: float = 2.3, width: float = 7.0, ax=None):
    """A Figure in the book style (the rc parameters apply when figure and axes are created),
    or the figure of the given axes ``ax`` (checked to hold nrows x ncols axes)."""
    if ax is not None:
        axes = np.asarray(ax, dtype=object).ravel()
        if axes.size != nrows * ncols or not all(hasattr(a, "plot") for a in axes):
            raise ValueError(
                f"ax must hold {nrows * ncols} matplotlib axes ({nrows} x {ncols}), got {ax!r}"
            )
        axes = axes.reshape(nrows, ncols)
        return axes.flat[0].figure, axes[:, 0] if ncols == 1 else axes
    with style.context():
        fig = Figure(figsize=(width, height * nrows), layout="constrained")
        axes = fig.subplots(nrows, ncols, sharex=True, squeeze=False)
    return fig, axes[:, 0] if ncols == 1 else axes


def _finish(fig: Figure, result: SimResult, title: str, ax=None) -> Figure:
    """The title: the figure's, the variant's settings (if any), an early stop (if any). With
    given axes ``ax`` it goes on the first of them, so the caller's figure keeps its own."""
    variant = variant_label(result.scenario)
    sup = f"{title}\n{variant}" if variant else title
    if not result.success:
        sup = f"{sup}\n(run stopped early: {result.message})"
    if ax is not None:
        np.asarray(ax, dtype=object).flat[0].set_title(sup, fontsize=10)
    else:
        fig.suptitle(sup, fontsize=11)
    return fig


def fig3_tracking_error(result: SimResult, show_precision: bool = True, ax=None) -> Figure:
    """Fig. 3: tracking errors e_x = x - x_d (mm) and e_theta = theta - theta_d (mrad).

    With ``show_precision`` the box precision Delta_i / K_p,i of the boundary layer
    (|s_p,i| <= Delta_i implies |e_p,i| <= Delta_i / K_p,i once the transient has died out)
    is drawn.
    """
    fig, (ax1, ax2) = _figure(2, ax=ax)
    e = result.e_p * 1e3
    bound = result.scenario.gains.precision_band * 1e3
    for a, k, lab, unit in (
        (ax1, 0, r"$e_x = x - x_d$", "mm"),
        (ax2, 1, r"$e_\theta = \theta - \theta_d$", "mrad"),
    ):
        a.plot(result.t, e[:, k], color=style.ROLE["actual"], label=lab)
        if show_precision:
            a.axhline(
                bound[k], color=style.ROLE["bound"], ls="--", lw=1.2, label=r"$\pm\Delta_i/K_{p,i}$"
            )
            a.axhline(-bound[k], color=style.ROLE["bound"], ls="--", lw=1.2)
        a.set_ylabel(f"{lab} [{unit}]")
        a.legend(loc="upper right")
    ax2.set_xlabel("t [s]")
    return _finish(fig, result, "Fig. 3: tracking error of the object's position", ax)


def fig4_internal_force(result: SimResult, ax=None) -> Figure:
    """Fig. 4: internal force f_int = [f_int,x, f_int,y, m_int,z] against its desired value (38)."""
    fig, axes = _figure(3, ax=ax)
    labels = (r"$f_{int,x}$ [N]", r"$f_{int,y}$ [N]", r"$m_{int,z}$ [N m]")
    for k, a in enumerate(axes):
        a.plot(result.t, result.f[:, k], color=style.ROLE["actual"], label="measured")
        a.plot(
            result.t,
            result.f_des[:, k],
            color=style.ROLE["desired"],
            ls="--",
            lw=1.2,
            label="desired",
        )
        a.set_ylabel(labels[k])
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("t [s]")
    return _finish(fig, result, r"Fig. 4: internal force $f_{int}$", ax)


def fig5_contact_force(result: SimResult, ax=None) -> Figure:
    """Fig. 5: contact force f_n against f_nd = -50 - 25 sin(0.5 pi t) (38)."""
    fig, (a,) = _figure(1, height=3.2, ax=ax)
    a.plot(result.t, result.f[:, 3], color=style.ROLE["actual"], label=r"$f_n$")
    a.plot(
        result.t,
        result.f_des[:, 3],
        color=style.ROLE["desired"],
        ls="--",
        lw=1.2,
        label=r"$f_{nd}$",
    )
    a.set_ylabel(r"$f_n$ [N]")
    a.set_xlabel("t [s]")
    a.legend(loc="upper right")
    return _finish(fig, result, r"Fig. 5: contact force $f_n$", ax)


def fig6_switching_functions(result: SimResult, ax=None) -> Figure:
    """Fig. 6: the switching functions s_i (22), with the boundary layer +-Delta_i."""
    fig, axes = _figure(3, 2, height=2.0, width=8.0, ax=ax)
    gains = result.scenario.gains
    for k, a in enumerate(axes.T.flat):
        a.plot(result.t, result.s[:, k], color=style.ROLE["actual"])
        if gains.switching == "sat":
            for sgn in (1, -1):
                a.axhline(sgn * gains.Delta_vector[k], color=style.ROLE["bound"], ls="--", lw=1.0)
        a.set_ylabel(S_LABELS[k], fontsize=9)
    for a in axes[-1]:
        a.set_xlabel("t [s]")
    return _finish(
        fig, result, r"Fig. 6: switching functions $s$ and the boundary layer $\pm\Delta_i$", ax
    )


def torques(result: SimResult, robot: int, ax=None) -> Figure:
    """Joint torques tau_i1, tau_i2, tau_i3 of robot ``robot`` (1 or 2), N m (Figs. 7-8)."""
    if robot not in (1, 2):
        raise ValueError(f"robot must be 1 or 2, got {robot!r}")
    fig, (a,) = _figure(1, height=3.4, ax=ax)
    colors = (
        style.OKABE_ITO["blue"],
        style.OKABE_ITO["vermillion"],
        style.OKABE_ITO["bluish_green"],
    )
    for j in range(3):
        a.plot(
            result.t,
            result.tau[:, 3 * (robot - 1) + j],
            color=colors[j],
            ls=("-", "--", "-.")[j],
            label=rf"$\tau_{{{robot}{j + 1}}}$",
        )
    a.set_ylabel(r"$\tau$ [N m]")
    a.set_xlabel("t [s]")
    a.legend(loc="upper right", ncols=3)
    return _finish(fig, result, f"Fig. {6 + robot}: joint torques of robot {robot}", ax)


def fig7_torques_robot1(result: SimResult, ax=None) -> Figure:
    """Fig. 7: joint torques of robot 1."""
    return torques(result, 1, ax)


def fig8_torques_robot2(result: SimResult, ax=None) -> Figure:
    """Fig. 8: joint torques of robot 2."""
    return torques(result, 2, ax)


def reaching_phase(
    result: SimResult, bound: ReachingBound, t_reach: float | None = None, ax=None
) -> Figure:
    """||s(t)|| against the corrected envelope (28), the envelope as printed, and t_max (26)."""
    fig, (a,) = _figure(1, height=3.6, ax=ax)
    t = result.t
    a.semilogy(
        t,
        np.linalg.norm(result.s, axis=1),
        color=style.ROLE["actual"],
        label=r"$\|s(t)\|$ (simulated)",
    )
    env = reaching_envelope(t, bound)
    pos = env > 0
    a.semilogy(
        t[pos],
        env[pos],
        color=style.ROLE["bound"],
        ls="--",
        label="(28), corrected: $\\sqrt{2/k_r'}$",
    )
    envp = reaching_envelope(t, bound, printed=True)
    pos = envp > 0
    a.semilogy(
        t[pos],
        envp[pos],
        color=style.OKABE_ITO["orange"],
        ls=":",
        label="(28) as printed: $\\sqrt{2/k_r''}$",
    )
    a.axvline(
        bound.t_max,
        color=style.ROLE["desired"],
        ls="-.",
        lw=1.0,
        label=f"$t_{{max}}$ = {bound.t_max:.3f} s (26)",
    )
    if t_reach is not None and np.isfinite(t_reach):
        a.axvline(
            t_reach,
            color=style.OKABE_ITO["bluish_green"],
            lw=1.0,
            label=f"measured reaching {t_reach:.3f} s",
        )
    a.set_xlabel("t [s]")
    a.set_ylabel(r"$\|s\|$ [SI, mixed units]")  # rows in m/s, rad/s and N-based units
    a.legend(loc="upper right", fontsize=9)
    return _finish(fig, result, "Reaching phase: $\\|s(t)\\|$ against the bound of Theorem 1", ax)


def precision_histogram(mc, ax=None) -> Figure:
    """Histogram of the precision ratio of a Monte Carlo
    (:func:`dualarm.studies.montecarlo.monte_carlo`).

    The ratio is max |e_p,i| / (Delta_i / K_p,i) after the transient: <= 1 keeps the box
    precision of the boundary layer.
    """
    fig, (a,) = _figure(1, height=3.2, ax=ax)
    finite = mc.ratio[np.isfinite(mc.ratio)]
    a.hist(finite, bins=30, color=style.ROLE["actual"], alpha=0.85)
    a.axvline(1.0, color=style.ROLE["bound"], ls="--", label="box precision")
    a.set_xlabel(r"$\max_i |e_{p,i}| \,/\, (\Delta_i / K_{p,i})$ after the transient [-]")
    a.set_ylabel("number of runs")
    a.legend(loc="upper left")
    title = (
        f"Monte Carlo: {mc.n_runs} plants inside the uncertainty box, "
        f"{mc.fraction_within:.1%} within the precision"
    )
    if ax is None:
        fig.suptitle(title, fontsize=11)
    else:
        a.set_title(title, fontsize=10)
    return fig
