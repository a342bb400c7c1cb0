"""Markdown tables for the chapters: the Section IV numbers, the entry-by-entry check of (34)."""

from __future__ import annotations

import numpy as np
import sympy as sp

from dualarm.checks.eq34 import compare_with_paper
from dualarm.sim.scenario import paper_scenario

__all__ = ["scenario_table", "comparison_markdown"]


def _v(values, fmt: str = "g") -> str:
    return "[" + ", ".join(format(float(v), fmt) for v in np.ravel(values)) + "]"


#: The units of the six rows of s (and of Delta), of T (and of eps, T_d) and of R, in the order
#: f_int,x, f_int,y, m_int,z, f_n, x, theta: the length rows first, the angle rows (m_int,z and
#: theta) second.
_ROWS = "{0} (rows f_int,x, f_int,y, f_n, x); {1} (rows m_int,z, θ)"
#: The units of beta_i = [beta_i1 .. beta_i6] of (35).
_BETA_UNITS = "kg m² (β_i1..β_i3), kg m (β_i4..β_i6)"


def scenario_table(scenario=None) -> str:
    """Every number of the Section IV scenario as a Markdown table (quantity, symbol, value, unit).

    The values are read from the scenario's frozen dataclasses, so the table shows what the code
    actually uses (change the scenario and the table follows).
    """
    sc = paper_scenario() if scenario is None else scenario
    system, unc, dist, gains, traj = (
        sc.system,
        sc.uncertainty,
        sc.disturbances,
        sc.gains,
        sc.trajectory,
    )
    links = system.arm1.links
    geo = system.geometry
    w_x, w_f = traj.x_omega / np.pi, traj.fn_omega / np.pi
    rows = [
        ("link masses (each robot)", "$m_{i1}, m_{i2}, m_{i3}$", _v([lk.m for lk in links]), "kg"),
        ("link inertias", "$I_{i1}, I_{i2}, I_{i3}$", _v([lk.I for lk in links]), "kg m²"),
        ("centres of mass", "$l_{ic1}, l_{ic2}, l_{ic3}$", _v([lk.lc for lk in links]), "m"),
        ("link lengths", "$L_{i1}, L_{i2}, L_{i3}$", _v([lk.L for lk in links]), "m"),
        ("lumped parameters (35)", r"$\beta_i$", _v(system.arm1.beta, ".4g"), _BETA_UNITS),
        ("object mass, inertia", "$m_0, I_0$", _v(system.obj.beta), "kg, kg m²"),
        ("bases at $(-d_1, 0)$, $(d_2, 0)$", "$d_1, d_2$", _v([geo.d1, geo.d2]), "m"),
        ("radius of the circle (37)", "$d_3$", f"{geo.d3:g}", "m"),
        ("load sharing (10)", r"$\alpha$", f"{geo.alpha:g}", "1"),
        ("gravity, along $-Y$", "$g$", f"{geo.g:g}", "m/s²"),
        (
            "robot disturbance",
            r"$\tilde f_i(t)$",
            f"{_v(dist.arm_amplitude)} sin({dist.omega / np.pi:g}π t)",
            "N m (joint torques)",
        ),
        (
            "object disturbance",
            r"$\tilde f_0(t)$",
            f"{_v(dist.object_amplitude)} sin({dist.omega / np.pi:g}π t)",
            "N, N, N m",
        ),
        (
            "estimates",
            r"$\hat\beta_i$; $\hat\beta_0$",
            f"{_v(unc.beta_hat_arm)}; {_v(unc.beta_hat_object)}",
            _BETA_UNITS + "; kg, kg m²",
        ),
        (
            "parameter error bounds (7)",
            r"$\delta\beta_i$; $\delta\beta_0$",
            f"{_v(unc.delta_beta_arm)}; {_v(unc.delta_beta_object)}",
            _BETA_UNITS + "; kg, kg m²",
        ),
        (
            "disturbance bounds (7)",
            r"$\delta\tilde f_i$; $\delta\tilde f_0$",
            f"{_v(unc.delta_f_arm)}; {_v(unc.delta_f_object)}",
            "N m; N, N, N m",
        ),
        ("desired position (38)", "$x_d(t)$", f"{-traj.x_amp:g} cos({w_x:g}π t)", "m"),
        ("desired orientation (38)", r"$\theta_d(t)$", r"$-\arcsin(x_d / d_3)$", "rad"),
        ("desired internal force (38)", r"$f_{int,d}$", "[0, 0, 0]", "N, N, N m"),
        (
            "desired contact force (38)",
            "$f_{nd}(t)$",
            f"{traj.fn_mean:g} {'-' if traj.fn_amp < 0 else '+'} {abs(traj.fn_amp):g} "
            f"sin({w_f:g}π t)",
            "N",
        ),
        (
            "force weights (22)",
            "$K_f$",
            f"diag{_v(gains.Kf_vector)}",
            "1/kg, 1/kg, 1/(kg m²), 1/kg",
        ),
        ("position gains (22)", "$K_p$", f"diag{_v(gains.Kp_vector)}", "1/s"),
        (
            "reaching gain (24)",
            "$R$",
            f"diag{_v(np.diag(gains.R_matrix))}",
            _ROWS.format("kg/s", "kg m²/s"),
        ),
        ("switching gain (24)", r"$\epsilon$", f"{gains.eps:g}", _ROWS.format("N", "N m")),
        ("boundary layers", r"$\Delta$", _v(gains.Delta_vector), _ROWS.format("m/s", "rad/s")),
        ("control period (our choice)", "$h$", f"{sc.Ts * 1e3:g}", "ms"),
    ]
    lines = ["| quantity | symbol | value | unit |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    return "\n".join(lines)


def comparison_markdown() -> str:
    """The entry-by-entry comparison of (34) as a Markdown table (for the book).

    Returns
    -------
    str
        One row per entry: the name, the printed entry in LaTeX, and "confirmed" or the
        non-zero difference.
    """
    rows = ["| entry | printed in (34) | Lagrange derivation |", "|---|---|---|"]
    for c in compare_with_paper():
        verdict = "confirmed" if c.matches else f"differs by ${sp.latex(c.difference)}$"
        label, index = c.name.split("_")
        rows.append(f"| ${label}_{{{index}}}$ | ${sp.latex(c.printed)}$ | {verdict} |")
    return "\n".join(rows)
