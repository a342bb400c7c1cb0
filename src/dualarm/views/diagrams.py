"""Drawings of the model: one arm (the paper's Fig. 2), the sampled loop, the object's free body.

:func:`draw_sampled_loop` is the block diagram of the closed loop the book simulates (plant,
force sensor, zero-order hold, controller, and the force loop that "+ B f" closes);
:func:`draw_free_body` the object with the grasp wrenches F_1, F_2, its weight and the contact
force F_c, computed by :func:`object_wrenches` from (11).

:func:`draw_arm` draws robot ``i`` at the joint angles ``qi`` with every quantity of Section IV
that describes it: the base frame x_i y_i, the relative joint angles q_i1, q_i2, q_i3 (each
measured from the previous link's direction, counter-clockwise positive *in the robot's own
frame*), the link lengths L_ij, the centres of mass at l_icj, and the end-effector frame
x_ei y_ei at the angle theta_ei = q_i1 + q_i2 + q_i3.

Robot 1 is drawn in its own frame. Robot 2 is drawn as it is seen in the world frame, relative to
its base: its frame is mirrored (x_2 along -X), so the same positive joint angle turns
*clockwise* on the page. This is the mirror p = [d2 - x_e2, y_e2, -theta_2] of Section IV.

The kinematics come from :func:`dualarm.model.arm.joint_positions`; nothing is recomputed here but
the
drawing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib import patches
from matplotlib import pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from dualarm.base import validate as _validate
from dualarm.model.arm import joint_positions
from dualarm.model.closed_chain import object_dynamics, surface_jacobian
from dualarm.model.params import ArmParams, System
from dualarm.model.plant import manifold_state
from dualarm.sim.scenario import Scenario, desired_motion
from dualarm.views import style

__all__ = [
    "draw_arm",
    "draw_both_arms",
    "drawn_points",
    "SAMPLED_LOOP_BLOCKS",
    "draw_sampled_loop",
    "ObjectWrenches",
    "object_wrenches",
    "draw_free_body",
]

_FRAME = 0.22  # length of the frame arrows [m]
_ARC = (0.4, 0.26, 0.2, 0.3)  # arc radii of q_i1, q_i2, q_i3, theta_ei [m]


def draw_both_arms(scenario: Scenario, t: float) -> Figure:
    """Both robots at time ``t`` of the scenario's desired motion (on the constraint manifold,
    the scenario's elbows), side by side with :func:`draw_arm`'s labels: robot 1 in its own
    frame (left), robot 2 as seen in the world frame (right).

    Parameters
    ----------
    scenario : Scenario
    t : float
        Time of the desired motion (38), s, 0 <= t <= 1e4.
    """
    _validate.instance(scenario, "scenario", Scenario)
    t = _validate.real(t, "t", lo=0.0, hi=1e4)
    system = scenario.system
    rp, _, _ = desired_motion(t, scenario.trajectory.vector, system.geometry.d3)
    q, _ = manifold_state(rp, np.zeros(2), system.lengths, system.geom, scenario.elbow)
    with style.context():
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    draw_arm(q[:3], 1, system.arm1, ax=axes[0], title="Robot 1, in its own frame")
    draw_arm(q[3:], 2, system.arm2, ax=axes[1], title="Robot 2, seen in the world frame")
    return fig


def drawn_points(qi, Li, i: int = 1) -> np.ndarray:
    """[base, elbow, wrist, tip] (4, 2) as drawn: robot 1 in its own frame, robot 2 mirrored.

    Robot 2's points are (X - d2, Y) in the world frame, i.e. (-x, y) of its own frame.
    """
    pts = np.array(joint_positions(np.asarray(qi, dtype=float), np.asarray(Li, dtype=float)))
    if i == 2:
        pts[:, 0] = -pts[:, 0]
    return pts


def _page_angle(a: float, i: int) -> float:
    """Direction angle a of the robot's own frame, as seen on the page."""
    return a if i == 1 else np.pi - a


def _arrow(ax: Axes, origin, angle: float, text: str, color: str, length: float = _FRAME):
    d = length * np.array([np.cos(angle), np.sin(angle)])
    ax.annotate(
        "",
        xy=origin + d,
        xytext=origin,
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.4, "shrinkA": 0, "shrinkB": 0},
        zorder=6,
    )
    ax.text(
        *(origin + 1.22 * d), text, color=color, ha="center", va="center", fontsize=11, zorder=6
    )


def _angle_arc(
    ax: Axes, centre, start: float, sweep: float, radius: float, text: str, color: str
) -> None:
    """An arc from page angle ``start`` turning by ``sweep`` (rad), with an arrowhead and label."""
    lo, hi = (start, start + sweep) if sweep >= 0 else (start + sweep, start)
    ax.add_patch(
        patches.Arc(
            centre,
            2 * radius,
            2 * radius,
            theta1=np.degrees(lo),
            theta2=np.degrees(hi),
            color=color,
            lw=1.4,
            zorder=5,
        )
    )
    end = start + sweep
    back = end - 0.12 * np.sign(sweep)
    p_end = centre + radius * np.array([np.cos(end), np.sin(end)])
    p_back = centre + radius * np.array([np.cos(back), np.sin(back)])
    ax.annotate(
        "",
        xy=p_end,
        xytext=p_back,
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2, "shrinkA": 0, "shrinkB": 0},
        zorder=5,
    )
    mid = start + 0.5 * sweep
    ax.text(
        *(centre + (radius + 0.1) * np.array([np.cos(mid), np.sin(mid)])),
        text,
        color=color,
        ha="center",
        va="center",
        fontsize=10,
        zorder=7,
        bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5, "alpha": 0.85},
    )


def draw_arm(
    qi,
    i: int = 1,
    arm: ArmParams | None = None,
    ax: Axes | None = None,
    *,
    title: str | None = None,
) -> Figure:
    """Draw robot ``i`` at joint angles ``qi`` with its frames, angles, lengths and centres of mass.

    Parameters
    ----------
    qi : array_like (3,)
        Joint angles [q_i1, q_i2, q_i3] [rad] in the robot's own frame.
    i : {1, 2}
        Robot 1 is drawn in its own base frame; robot 2 as seen in the world frame (mirrored,
        relative to its base at (d2, 0)).
    arm : ArmParams, optional
        Link data (default: the paper's arm).
    ax : matplotlib Axes, optional
        Draw into these axes; by default a new figure is made.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    qi = _validate.array(qi, "qi", (3,))
    if i not in (1, 2):
        raise ValueError(f"i must be 1 or 2, got {i!r}")
    arm = ArmParams() if arm is None else arm
    Li = arm.Li
    lc = np.array([lk.lc for lk in arm.links])
    color = style.ROLE[f"robot{i}"]
    pts = drawn_points(qi, Li, i)
    own = np.cumsum(qi)  # absolute link angles in the robot's own frame
    page = np.array([_page_angle(a, i) for a in own])

    with style.context():
        if ax is None:
            fig, ax = plt.subplots(figsize=(5.5, 4.8))
        else:
            fig = ax.figure
        # frames: the base frame, and for robot 2 the world X for comparison
        _arrow(ax, pts[0], _page_angle(0.0, i), f"$x_{i}$", color)
        _arrow(ax, pts[0], np.pi / 2, f"$y_{i}$", color)
        if i == 2:
            _arrow(ax, pts[0] + np.array([0.0, -0.12]), 0.0, "$X$", style.ROLE["world"], 0.2)
        ax.add_patch(
            patches.Polygon(
                [(-0.06, 0.0), (0.06, 0.0), (0.09, -0.07), (-0.09, -0.07)],
                closed=True,
                facecolor=color,
                alpha=0.35,
                zorder=2,
            )
        )
        # links, joints, centres of mass, lengths
        ax.plot(pts[:, 0], pts[:, 1], color=color, lw=5, solid_capstyle="round", zorder=3)
        ax.scatter(
            pts[:3, 0],
            pts[:3, 1],
            s=46,
            facecolor="white",
            edgecolor=color,
            linewidth=1.8,
            zorder=4,
        )
        for j in range(3):
            u = np.array([np.cos(page[j]), np.sin(page[j])])
            n = np.array([-u[1], u[0]])
            com = pts[j] + lc[j] * u
            ax.plot(*com, marker="o", ms=7, mfc="black", mec="white", zorder=5)
            ax.text(
                *(0.5 * (pts[j] + pts[j + 1]) + 0.11 * n),
                f"$L_{{{i}{j + 1}}}$",
                ha="center",
                va="center",
                fontsize=10,
                color=color,
                zorder=7,
            )
            ax.text(
                *(com - 0.1 * n),
                f"$l_{{{i}c{j + 1}}}$",
                ha="center",
                va="center",
                fontsize=9,
                color="black",
                zorder=7,
            )
        # relative joint angles, each from the previous link's direction (dashed extension)
        refs = [_page_angle(0.0, i), page[0], page[1]]
        for j in range(3):
            r0 = refs[j]
            ext = pts[j] + 0.3 * np.array([np.cos(r0), np.sin(r0)])
            ax.plot(
                [pts[j, 0], ext[0]],
                [pts[j, 1], ext[1]],
                ls=":",
                lw=1.2,
                color=style.ROLE["world"],
                zorder=2,
            )
            sweep = qi[j] if i == 1 else -qi[j]
            _angle_arc(ax, pts[j], r0, sweep, _ARC[j], f"$q_{{{i}{j + 1}}}$", style.ROLE["world"])
        # end-effector frame and theta_ei
        tip = pts[3]
        _arrow(ax, tip, page[2], f"$x_{{e{i}}}$", "black", 0.22)
        _arrow(
            ax, tip, page[2] + (np.pi / 2 if i == 1 else -np.pi / 2), f"$y_{{e{i}}}$", "black", 0.22
        )
        ref = _page_angle(0.0, i)
        ax.plot(
            [tip[0], tip[0] + 0.3 * np.cos(ref)],
            [tip[1], tip[1]],
            ls=":",
            lw=1.2,
            color=style.ROLE["world"],
        )
        th = own[2] if i == 1 else -own[2]
        _angle_arc(
            ax,
            tip,
            ref,
            float(np.angle(np.exp(1j * th))),
            _ARC[3],
            f"$\\theta_{{e{i}}}$",
            style.ROLE["highlight"],
        )
        ax.set_aspect("equal")
        lo, hi = pts.min(axis=0) - 0.45, pts.max(axis=0) + 0.45
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(min(lo[1], -0.25), hi[1])
        if i == 1:
            ax.set(xlabel="$x_1$ [m] (robot 1's own frame)", ylabel="$y_1$ [m]")
        else:
            ax.set(xlabel="$X - d_2$ [m] (world frame, from robot 2's base)", ylabel="$Y$ [m]")
        if title:
            ax.set_title(title)
    return fig


#: The blocks of :func:`draw_sampled_loop`: name -> (label, centre (x, y) in axes units).
SAMPLED_LOOP_BLOCKS: dict[str, tuple[str, tuple[float, float]]] = {
    "reference": ("desired\n$r_{pd}(t),\\ f_d(t)$", (0.09, 0.62)),
    "controller": ("controller (33)\n$\\tau_n = \\tau(q, \\dot q, f_m, \\int e_f)$", (0.33, 0.62)),
    "zoh": ("zero-order hold\nperiod $h$", (0.57, 0.62)),
    "plant": ("plant (12)\n$q, \\dot q;\\ f$ algebraic in $\\tau$", (0.83, 0.62)),
    "force_sensor": ("force sensor\n$f_m = f(t_n^-)$", (0.57, 0.22)),
    "joint_sensors": ("joint sensors\n$q(t_n), \\dot q(t_n)$", (0.83, 0.22)),
}


def _block(ax: Axes, name: str, color: str) -> None:
    label, (x, y) = SAMPLED_LOOP_BLOCKS[name]
    ax.text(
        x,
        y,
        label,
        ha="center",
        va="center",
        fontsize=9,
        gid=name,
        bbox={"boxstyle": "round,pad=0.5", "facecolor": "white", "edgecolor": color, "lw": 1.6},
        zorder=3,
    )


def _link(ax: Axes, a, b, color: str, text: str = "", style_: str = "-|>", rad: float = 0.0):
    ax.annotate(
        "",
        xy=b,
        xytext=a,
        arrowprops={
            "arrowstyle": style_,
            "color": color,
            "lw": 1.5,
            "shrinkA": 0,
            "shrinkB": 0,
            "connectionstyle": f"arc3,rad={rad}",
        },
        zorder=2,
    )
    if text:
        mid = 0.5 * (np.asarray(a) + np.asarray(b))
        ax.text(*mid, text, fontsize=8.5, color=color, ha="center", va="bottom", zorder=4)


def draw_sampled_loop(ax: Axes | None = None) -> Figure:
    """Block diagram of the sampled closed loop of the book (chapter 7).

    The controller evaluates (33) at each t_n = n h from the sampled joint states and the force
    the sensor measured (the force the previous torque produced); a zero-order hold applies the
    torque for the control period h. The measured force enters the law twice, in "+ B f" and in
    e_f = f_m - f_d: that is the force loop (highlighted), closed through the plant, in which f
    depends algebraically on tau.
    """
    with style.context():
        if ax is None:
            fig, ax = plt.subplots(figsize=(9.0, 3.6))
        else:
            fig = ax.figure
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.axis("off")
        world, force = style.ROLE["world"], style.ROLE["highlight"]
        for name in SAMPLED_LOOP_BLOCKS:
            _block(ax, name, force if name == "force_sensor" else world)
        y = 0.62
        _link(ax, (0.15, y), (0.22, y), world)
        _link(ax, (0.445, y), (0.49, y), world, r"$\tau_k$")
        _link(ax, (0.65, y), (0.72, y), world, r"$\tau(t)$")
        # plant -> sensors (down), sensors -> controller (back, below)
        _link(ax, (0.86, 0.53), (0.86, 0.31), world, "")
        ax.text(0.875, 0.42, r"$q, \dot q$", fontsize=8.5, color=world, ha="left")
        _link(ax, (0.80, 0.53), (0.62, 0.31), force, "")
        ax.text(0.74, 0.40, r"$f$", fontsize=9, color=force, ha="left")
        ax.plot([0.83, 0.83, 0.40], [0.15, 0.06, 0.06], color=world, lw=1.5, zorder=2)
        _link(ax, (0.40, 0.06), (0.40, 0.53), world)
        _link(ax, (0.50, 0.22), (0.30, 0.53), force, "", rad=0.2)
        ax.text(
            0.25,
            0.30,
            "force loop:\n$+Bf_m$ and $e_f = f_m - f_d$ in $\\ddot r_{eq}$",
            fontsize=8.5,
            color=force,
            ha="center",
        )
        ax.set_title("The sampled loop: sample at $t_n$, compute, hold for $h$", fontsize=10)
    return fig


@dataclass(frozen=True)
class ObjectWrenches:
    """The wrenches on the object, world coordinates (N, N, N m), from (11).

    Attributes
    ----------
    F1, F2 : ndarray (3,)
        What the hands apply (grasp wrenches of (2)).
    Fc : ndarray (3,)
        J_c^T f_n, the force the object exerts on the surface (9); the surface pushes with -F_c.
    weight : ndarray (3,)
        -G_0 = [0, -m_0 g, 0].
    f_int : ndarray (3,)
        (1 - alpha) F_1 - alpha F_2 (10).
    p : ndarray (3,)
        The object pose.
    """

    F1: np.ndarray
    F2: np.ndarray
    Fc: np.ndarray
    weight: np.ndarray
    f_int: np.ndarray
    p: np.ndarray


def object_wrenches(
    p, f, system: System | None = None, pdd=None, disturbance=None
) -> ObjectWrenches:
    """F_1, F_2 from (11) for the object at pose ``p`` under f = [f_int; f_n] (4,).

    F_1 = alpha W + f_int, F_2 = (1 - alpha) W - f_int, W = M_0 pdd + G_0 + F_c + f~_0, with
    pdd (default 0, a quasi-static pose) and the object disturbance f~_0 (default 0).
    """
    system = System() if system is None else system
    p = _validate.array(p, "p", (3,))
    f = _validate.array(f, "f", (4,))
    pdd = np.zeros(3) if pdd is None else _validate.array(pdd, "pdd", (3,))
    dist = np.zeros(3) if disturbance is None else _validate.array(disturbance, "disturbance", (3,))
    M0, G0 = object_dynamics(system.beta[:2], system.geometry.g)
    Fc = surface_jacobian(p) * f[3]
    W = M0 @ pdd + G0 + Fc + dist
    alpha = float(system.geometry.alpha)
    return ObjectWrenches(
        F1=alpha * W + f[:3],
        F2=(1 - alpha) * W - f[:3],
        Fc=Fc,
        weight=-G0,
        f_int=f[:3].copy(),
        p=p,
    )


def draw_free_body(
    wrenches: ObjectWrenches, ax: Axes | None = None, scale: float = 0.004
) -> Figure:
    """Free-body diagram of the object: the grasp forces F_1, F_2 (at the object, from each
    hand), its weight and the surface reaction -F_c, as arrows of ``scale`` m per N; the
    moments m_1z, m_2z are written beside the hands. The circle's tangent is drawn for reference.
    """
    w = wrenches
    with style.context():
        if ax is None:
            fig, ax = plt.subplots(figsize=(5.6, 4.6))
        else:
            fig = ax.figure
        c = w.p[:2]
        ax.add_patch(patches.Circle(c, 0.03, color=style.ROLE["object"], zorder=4))
        n = c / np.linalg.norm(c)
        tangent = np.array([-n[1], n[0]])
        ax.plot(
            *np.array([c - 0.35 * tangent, c + 0.35 * tangent]).T,
            color=style.ROLE["surface"],
            lw=1.0,
            ls=":",
            zorder=1,
        )
        arrows = (
            (w.F1, "$F_1$", style.ROLE["robot1"]),
            (w.F2, "$F_2$", style.ROLE["robot2"]),
            (w.weight, "$-G_0$ (weight)", style.ROLE["world"]),
            (-w.Fc, "$-F_c$ (surface)", style.ROLE["surface"]),
        )
        # Both hands act at the grasp point; F_1 and F_2 are drawn from points 4 cm apart so
        # that equal grasp forces stay visible.
        starts = (c - [0.04, 0.0], c + [0.04, 0.0], c, c)
        for (F, text, color), o in zip(arrows, starts, strict=True):
            d = scale * F[:2]
            ax.annotate(
                "",
                xy=o + d,
                xytext=o,
                arrowprops={
                    "arrowstyle": "-|>",
                    "color": color,
                    "lw": 2.0,
                    "shrinkA": 0,
                    "shrinkB": 0,
                },
                zorder=5,
            )
            ha = {"$F_1$": "right", "$F_2$": "left"}.get(text, "center")
            ax.text(*(o + 1.12 * d), text, color=color, ha=ha, va="center", fontsize=10)
        ax.text(
            0.02,
            0.97,
            f"$m_{{1z}}$ = {w.F1[2]:.2f} N m, $m_{{2z}}$ = {w.F2[2]:.2f} N m, "
            f"$f_{{int}}$ = [{w.f_int[0]:.1f}, {w.f_int[1]:.1f}, {w.f_int[2]:.2f}]",
            transform=ax.transAxes,
            fontsize=8.5,
            va="top",
        )
        ax.set_aspect("equal")
        ax.set_xlabel("$X$ [m]")
        ax.set_ylabel("$Y$ [m]")
        ax.set_title(f"Forces on the object ({scale * 1e3:g} mm per N)", fontsize=10)
        span = max(0.45, 1.25 * scale * max(np.linalg.norm(F[:2]) for F, _, _ in arrows))
        ax.set_xlim(c[0] - span, c[0] + span)
        ax.set_ylim(c[1] - span, c[1] + span)
    return fig
