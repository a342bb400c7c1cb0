"""The paper's figures from a :class:`~dualarm.simulate.SimResult`: one function per figure.

Every function takes a result (and optionally axes) and returns a matplotlib Figure; nothing is
computed here that the library does not already compute. Figures use :mod:`dualarm.views.style`
(Okabe-Ito colours, white face so they read on light and dark pages) and the paper's symbols
with units.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dualarm.bounds import ReachingBound, reaching_envelope
from dualarm.simulate import SimResult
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
]

S_LABELS = (
    r"$s_{f,1}$ ($f_{int,x}$)",
    r"$s_{f,2}$ ($f_{int,y}$)",
    r"$s_{f,3}$ ($m_{int,z}$)",
    r"$s_{f,4}$ ($f_n$)",
    r"$s_{p,1}$ ($x$)",
    r"$s_{p,2}$ ($\theta$)",
)


def _figure(nrows: int, ncols: int = 1, height: float = 2.3, width: float = 7.0):
    """A Figure in the book style (the rc parameters apply when figure and axes are created)."""
    with style.context():
        fig = Figure(figsize=(width, height * nrows), layout="constrained")
        axes = fig.subplots(nrows, ncols, sharex=True, squeeze=False)
    return fig, axes[:, 0] if ncols == 1 else axes


def _finish(fig: Figure, result: SimResult, title: str) -> Figure:
    sup = title if result.success else f"{title}\n(run stopped early: {result.message})"
    fig.suptitle(sup, fontsize=11)
    return fig


def _box_precision(result: SimResult) -> np.ndarray:
    gains = result.scenario.gains
    return gains.Delta_vector[4:] / gains.Kp_vector


def fig3_tracking_error(result: SimResult, show_precision: bool = True) -> Figure:
    """Fig. 3: tracking errors e_x = x - x_d (mm) and e_theta = theta - theta_d (mrad).

    With ``show_precision`` the box precision Delta_i / K_p,i of the boundary layer
    (|s_p,i| <= Delta_i implies |e_p,i| <= Delta_i / K_p,i once the transient has died out)
    is drawn.
    """
    fig, (ax1, ax2) = _figure(2)
    e = result.e_p * 1e3
    bound = _box_precision(result) * 1e3
    for ax, k, lab, unit in (
        (ax1, 0, r"$e_x = x - x_d$", "mm"),
        (ax2, 1, r"$e_\theta = \theta - \theta_d$", "mrad"),
    ):
        ax.plot(result.t, e[:, k], color=style.ROLE["actual"], label=lab)
        if show_precision:
            ax.axhline(
                bound[k], color=style.ROLE["bound"], ls="--", lw=1.2, label=r"$\pm\Delta_i/K_{p,i}$"
            )
            ax.axhline(-bound[k], color=style.ROLE["bound"], ls="--", lw=1.2)
        ax.set_ylabel(f"{lab} [{unit}]")
        ax.legend(loc="upper right")
    ax2.set_xlabel("t [s]")
    return _finish(fig, result, "Fig. 3: tracking error of the object's position")


def fig4_internal_force(result: SimResult) -> Figure:
    """Fig. 4: internal force f_int = [f_int,x, f_int,y, m_int,z] against its desired value (38)."""
    fig, axes = _figure(3)
    labels = (r"$f_{int,x}$ [N]", r"$f_{int,y}$ [N]", r"$m_{int,z}$ [N m]")
    for k, ax in enumerate(axes):
        ax.plot(result.t, result.f[:, k], color=style.ROLE["actual"], label="measured")
        ax.plot(
            result.t,
            result.f_des[:, k],
            color=style.ROLE["desired"],
            ls="--",
            lw=1.2,
            label="desired",
        )
        ax.set_ylabel(labels[k])
    axes[0].legend(loc="upper right")
    axes[-1].set_xlabel("t [s]")
    return _finish(fig, result, r"Fig. 4: internal force $f_{int}$")


def fig5_contact_force(result: SimResult) -> Figure:
    """Fig. 5: contact force f_n against f_nd = -50 - 25 sin(0.5 pi t) (38)."""
    fig, (ax,) = _figure(1, height=3.2)
    ax.plot(result.t, result.f[:, 3], color=style.ROLE["actual"], label=r"$f_n$")
    ax.plot(
        result.t,
        result.f_des[:, 3],
        color=style.ROLE["desired"],
        ls="--",
        lw=1.2,
        label=r"$f_{nd}$",
    )
    ax.set_ylabel(r"$f_n$ [N]")
    ax.set_xlabel("t [s]")
    ax.legend(loc="upper right")
    return _finish(fig, result, r"Fig. 5: contact force $f_n$")


def fig6_switching_functions(result: SimResult) -> Figure:
    """Fig. 6: the switching functions s_i (22), with the boundary layer +-Delta_i."""
    fig, axes = _figure(3, 2, height=2.0, width=8.0)
    gains = result.scenario.gains
    for k, ax in enumerate(axes.T.flat):
        ax.plot(result.t, result.s[:, k], color=style.ROLE["actual"])
        if gains.switching == "sat":
            for sgn in (1, -1):
                ax.axhline(sgn * gains.Delta_vector[k], color=style.ROLE["bound"], ls="--", lw=1.0)
        ax.set_ylabel(S_LABELS[k], fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    return _finish(
        fig, result, r"Fig. 6: switching functions $s$ and the boundary layer $\pm\Delta_i$"
    )


def torques(result: SimResult, robot: int) -> Figure:
    """Joint torques tau_i1, tau_i2, tau_i3 of robot ``robot`` (1 or 2), N m (Figs. 7-8)."""
    if robot not in (1, 2):
        raise ValueError(f"robot must be 1 or 2, got {robot!r}")
    fig, (ax,) = _figure(1, height=3.4)
    colors = (
        style.OKABE_ITO["blue"],
        style.OKABE_ITO["vermillion"],
        style.OKABE_ITO["bluish_green"],
    )
    for j in range(3):
        ax.plot(
            result.t,
            result.tau[:, 3 * (robot - 1) + j],
            color=colors[j],
            ls=("-", "--", "-.")[j],
            label=rf"$\tau_{{{robot}{j + 1}}}$",
        )
    ax.set_ylabel(r"$\tau$ [N m]")
    ax.set_xlabel("t [s]")
    ax.legend(loc="upper right", ncols=3)
    return _finish(fig, result, f"Fig. {6 + robot}: joint torques of robot {robot}")


def fig7_torques_robot1(result: SimResult) -> Figure:
    """Fig. 7: joint torques of robot 1."""
    return torques(result, 1)


def fig8_torques_robot2(result: SimResult) -> Figure:
    """Fig. 8: joint torques of robot 2."""
    return torques(result, 2)


def reaching_phase(result: SimResult, bound: ReachingBound, t_reach: float | None = None) -> Figure:
    """||s(t)|| against the corrected envelope (28), the envelope as printed, and t_max (26)."""
    fig, (ax,) = _figure(1, height=3.6)
    t = result.t
    ax.semilogy(
        t,
        np.linalg.norm(result.s, axis=1),
        color=style.ROLE["actual"],
        label=r"$\|s(t)\|$ (simulated)",
    )
    env = reaching_envelope(t, bound)
    pos = env > 0
    ax.semilogy(
        t[pos],
        env[pos],
        color=style.ROLE["bound"],
        ls="--",
        label="(28), corrected: $\\sqrt{2/k_r'}$",
    )
    envp = reaching_envelope(t, bound, printed=True)
    pos = envp > 0
    ax.semilogy(
        t[pos],
        envp[pos],
        color=style.OKABE_ITO["orange"],
        ls=":",
        label="(28) as printed: $\\sqrt{2/k_r''}$",
    )
    ax.axvline(
        bound.t_max,
        color=style.ROLE["desired"],
        ls="-.",
        lw=1.0,
        label=f"$t_{{max}}$ = {bound.t_max:.3f} s (26)",
    )
    if t_reach is not None and np.isfinite(t_reach):
        ax.axvline(
            t_reach,
            color=style.OKABE_ITO["bluish_green"],
            lw=1.0,
            label=f"measured reaching {t_reach:.3f} s",
        )
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\|s\|$")
    ax.legend(loc="upper right", fontsize=9)
    return _finish(fig, result, "Reaching phase: $\\|s(t)\\|$ against the bound of Theorem 1")


def precision_histogram(mc) -> Figure:
    """Histogram of the precision ratio of a Monte Carlo (:func:`dualarm.montecarlo.monte_carlo`).

    The ratio is max |e_p,i| / (Delta_i / K_p,i) after the transient: <= 1 keeps the box
    precision of the boundary layer.
    """
    fig, (ax,) = _figure(1, height=3.2)
    finite = mc.ratio[np.isfinite(mc.ratio)]
    ax.hist(finite, bins=30, color=style.ROLE["actual"], alpha=0.85)
    ax.axvline(1.0, color=style.ROLE["bound"], ls="--", label="box precision")
    ax.set_xlabel(r"$\max_i |e_{p,i}| \,/\, (\Delta_i / K_{p,i})$ after the transient [-]")
    ax.set_ylabel("runs")
    ax.legend(loc="upper left")
    fig.suptitle(
        f"Monte Carlo: {mc.n_runs} plants inside the uncertainty box, "
        f"{mc.fraction_within:.1%} within the precision",
        fontsize=11,
    )
    return fig
