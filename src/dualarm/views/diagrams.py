"""The paper's Fig. 2 redrawn from the model: one three-link arm with its joint angles.

:func:`draw_arm` draws robot ``i`` at the joint angles ``qi`` with every quantity of Section IV
that describes it: the base frame x_i y_i, the relative joint angles q_i1, q_i2, q_i3 (each
measured from the previous link's direction, counter-clockwise positive *in the robot's own
frame*), the link lengths L_ij, the centres of mass at l_icj, and the end-effector frame
x_ei y_ei at the angle theta_ei = q_i1 + q_i2 + q_i3.

Robot 1 is drawn in its own frame. Robot 2 is drawn as it is seen in the world frame, relative to
its base: its frame is mirrored (x_2 along -X), so the same positive joint angle turns
*clockwise* on the page. This is the mirror p = [d2 - x_e2, y_e2, -theta_2] of Section IV.

The kinematics come from :func:`dualarm.arm.joint_positions`; nothing is recomputed here but the
drawing.
"""

from __future__ import annotations

import numpy as np
from matplotlib import patches
from matplotlib import pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from dualarm import _validate
from dualarm.arm import joint_positions
from dualarm.params import ArmParams
from dualarm.views import style

__all__ = ["draw_arm", "drawn_points"]

_FRAME = 0.22  # length of the frame arrows [m]
_ARC = (0.4, 0.26, 0.2, 0.3)  # arc radii of q_i1, q_i2, q_i3, theta_ei [m]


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
