# ruff: noqa: E501  (a data table: one equation per entry reads better unwrapped)
"""Equation -> code -> test map for every numbered equation of the paper, (1)-(38).

Each entry gives the equation (LaTeX, abridged to one line), names the functions (dotted paths
inside :mod:`dualarm`) that implement it and the tests (``file::test``, the file relative to ``tests/``) that check it against an
independent computation. The test suite (``tests/unit/teaching/test_eqmap.py``) verifies that every function
and every test named here exists, so the map cannot silently go stale. The book renders it as a
table (:func:`as_markdown`): each equation number links to the equation where the book derives
it, each function to its entry in the API reference.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Entry", "EQUATIONS", "as_markdown"]


@dataclass(frozen=True)
class Entry:
    """One equation of the paper: what it is, where it is implemented and where it is tested."""

    #: The paper's equation number; the book labels the equation ``eq-<number>``.
    number: str
    #: The equation in LaTeX, abridged (the full form is in the chapter); ``&`` marks where a
    #: line may break.
    formula: str
    #: What it is, in words.
    what: str
    #: Dotted paths inside :mod:`dualarm`.
    functions: tuple[str, ...]
    #: ``file::test``, the file relative to ``tests/`` (``unit/model/test_arm.py::test_...``).
    tests: tuple[str, ...]


def _e(number, formula, what, functions, tests):
    return Entry(number, formula, what, tuple(functions.split()), tuple(tests.split()))


# One entry per equation, kept as a table (not reformatted).
# fmt: off
#: One :class:`Entry` per numbered equation of the paper, (1) to (38), in order.
EQUATIONS: tuple[Entry, ...] = (
    _e("1", r"M_i\ddot q_i + C_i\dot q_i + G_i & + J_i^T F_{ei} + \tilde f_i = \tau_i", "dynamics of robot i with the grasp wrench",
       "model.arm.arm_dynamics checks.threebody.threebody_system",
       "unit/checks/test_threebody.py::test_three_body_residuals_at_round_off"),
    _e("2", r"M_0\ddot p + C_0\dot p + G_0 + \tilde f_0 & = \sum_i F_i - F_c", "dynamics of the object",
       "model.closed_chain.object_dynamics checks.threebody.threebody_system",
       "unit/checks/test_threebody.py::test_three_body_equals_joint_space unit/model/test_closed_chain.py::test_object_model_36"),
    _e("3", r"F_{ei} = L_i^T F_i", "the grasp wrench in the robot's frame", "model.closed_chain.grasp_jacobian checks.threebody.threebody_solve",
       "unit/checks/test_threebody.py::test_three_body_equals_joint_space"),
    _e("4", r"\dot p = L_i(x_i)\,\dot x_i", "object velocity from the hand velocity", "model.closed_chain.grasp_jacobian",
       "unit/model/test_closed_chain.py::test_l_matrices "
       "unit/model/test_closed_chain.py::test_grasp_jacobians_against_finite_differences"),
    _e("5", r"p = \Phi_i(q_i),\ \dot p = A_i\dot q_i", "closure of each arm and its rates",
       "model.closed_chain.object_pose_from_arm model.closed_chain.grasp_jacobian model.closed_chain.grasp_jacobian_dot",
       "unit/model/test_closed_chain.py::test_object_pose_from_each_robot_is_the_world_pose "
       "unit/model/test_closed_chain.py::test_grasp_jacobians_against_finite_differences"),
    _e("6", r"M_i\ddot q_{ieq} + C_i\dot q_{ieq} + G_i & = Y_i\,\beta_i", "regressor of one arm and of the object", "model.arm.arm_regressor model.closed_chain.object_regressor",
       "unit/model/test_arm.py::test_regressor_identity_6 unit/model/test_closed_chain.py::test_object_regressor"),
    _e("7", r"\lvert\Delta\beta_i\rvert \le \delta\beta_i,\ \lvert\tilde f_i\rvert \le \delta\tilde f_i", "bounds of the modelling errors", "model.params.Uncertainty",
       "unit/model/test_params.py::test_paper_estimates_satisfy_the_bounds_of_7 unit/control/test_vsc.py::test_lyapunov_bound_31"),
    _e("8", r"\Phi_0(p) = 0", "environment constraint", "model.closed_chain.surface_constraint",
       "unit/model/test_closed_chain.py::test_phi_vanishes_on_manifold_states"),
    _e("9", r"F_c = J_c^T f_n", "contact force", "model.closed_chain.surface_jacobian model.closed_chain.surface_jacobian_dot",
       "unit/model/test_closed_chain.py::test_surface_jacobians unit/model/test_plant.py::test_multipliers_are_the_physical_forces"),
    _e("10", r"f_{int} = (1 - \alpha)F_1 - \alpha F_2", "internal force", "model.closed_chain.internal_force model.grasp.split_wrenches",
       "unit/model/test_closed_chain.py::test_internal_force_10 unit/checks/test_threebody.py::test_three_body_equals_joint_space "
       "unit/model/test_grasp.py::test_split_is_10_and_matches_the_plants_multipliers"),
    _e("11", r"F_1, F_2 \text{ from } M_0\ddot p + \dots,\ f_{int}", "the grasp wrenches from the object dynamics", "checks.threebody.threebody_solve model.grasp.join_wrenches",
       "unit/checks/test_threebody.py::test_three_body_equals_joint_space "
       "unit/model/test_grasp.py::test_join_rebuilds_the_hands_wrenches_from_the_plant"),
    _e("12", r"M\ddot q + C\dot q + G + \tilde f & = \tau - D^T f", "joint-space model of the closed chain", "model.plant.constrained_accelerations",
       "unit/model/test_plant.py::test_kkt_solution_satisfies_12_and_the_constraint "
       "unit/checks/test_threebody.py::test_three_body_equals_joint_space"),
    _e("13", r"M, C, G, D, \tilde f", "the terms of the chain model",
       "model.closed_chain.chain_dynamics model.closed_chain.constraint_jacobian model.closed_chain.disturbance_torque",
       "unit/model/test_closed_chain.py::test_chain_inertia_spd_and_kinetic_energy unit/model/test_closed_chain.py::test_d_is_dphi_dq "
       "unit/model/test_closed_chain.py::test_disturbance_torque_by_virtual_power"),
    _e("14", r"\Phi(q) = 0", "constraints of the closed chain", "model.closed_chain.constraints model.closed_chain.constraint_drift",
       "unit/model/test_closed_chain.py::test_phi_vanishes_on_manifold_states "
       "unit/model/test_closed_chain.py::test_ddot_qd_against_finite_differences"),
    _e("15", r"M\ddot q_{eq} + C\dot q_{eq} + G = Y\beta", "regressor of the chain", "model.closed_chain.chain_regressor",
       "unit/model/test_closed_chain.py::test_chain_regressor_identity_15"),
    _e("16", r"Y = [\,\alpha A_1^T Y_0 \;\; Y_1 \;\; 0 \,;\, \dots]", "equivalent object motion of each arm", "model.closed_chain.chain_regressor",
       "unit/model/test_closed_chain.py::test_chain_regressor_identity_15"),
    _e("17", r"r = [\Phi; \Psi],\ \dot r = J_q\dot q", "the transformed coordinates", "model.reduced.generalized_coordinates model.reduced.transformation_jacobian "
       "model.reduced.transformation_jacobian_inverse",
       "unit/model/test_reduced.py::test_jp_and_jq_against_finite_differences unit/model/test_reduced.py::test_closed_form_inverse"),
    _e("18", r"H\ddot r + C\dot r + G + \tilde F = T - Bf", "model in r coordinates", "model.reduced.reduced_dynamics",
       "unit/model/test_reduced.py::test_transformed_equation_18"),
    _e("19", r"H = J_q^{-T} M J_q^{-1},\ T = J_q^{-T}\tau", "the terms of the r model", "model.reduced.reduced_dynamics model.reduced.reduced_disturbance",
       "unit/model/test_reduced.py::test_transformed_equation_18 "
       "unit/model/test_reduced.py::test_h_symmetric_positive_definite"),
    _e("20", r"H\ddot r_{eq} + C\dot r_{eq} + G = Y\beta", "regressor in r coordinates", "model.reduced.reduced_regressor",
       "unit/model/test_reduced.py::test_reduced_regressor_identity_20"),
    _e("21", r"\dot q_{eq} = J_q^{-1}\dot r_{eq}", "joint-space reference rates", "model.reduced.reduced_regressor",
       "unit/model/test_reduced.py::test_reduced_regressor_identity_20 unit/control/test_vsc.py::test_torque_equals_joint_space_form_33"),
    _e("22", r"s_f = K_f \textstyle\int_0^t e_f,\ s_p = \dot e_p + K_p e_p", "switching function", "control.vsc.switching_function",
       "unit/control/test_vsc.py::test_switching_function_is_rdot_minus_rdot_eq"),
    _e("23", r"\textstyle\int_0^t e_f = 0,\ \dot e_p + K_p e_p = 0", "sliding mode", "control.vsc.switching_function",
       "unit/sim/loop/test_simulate.py::test_switching_function_stays_in_boundary_layer "
       "unit/sim/loop/test_simulate.py::test_force_tracking_from_integral_bound"),
    _e("24", r"T = Y\hat\beta - Rs - T_d & - \epsilon\,\mathrm{sgn}(s) + Bf", "the VSC law in r coordinates", "control.vsc.equivalent_velocities control.vsc.vsc_torque",
       "unit/control/test_vsc.py::test_torque_equals_joint_space_form_33 unit/control/test_vsc.py::test_lyapunov_bound_31"),
    _e("25", r"T_d = \delta T \circ \mathrm{sgn}(s)", "the uncertainty and disturbance bounds", "control.vsc.switching_amplitude control.vsc.uncertainty_bound control.vsc.disturbance_bound control.vsc.switching_term",
       "unit/control/test_vsc.py::test_lyapunov_bound_31 unit/control/test_vsc.py::test_switching_term_sat_and_sgn"),
    _e("26", r"t_r \le t_{\max} = \tfrac{2}{c_3}\ln\bigl(1 + \tfrac{c_3}{c_4}\sqrt{V_0}\bigr)", "reaching-time bound", "studies.bounds.reaching_time_bound",
       "unit/studies/test_bounds.py::test_t_max_solves_the_comparison_equation unit/studies/test_bounds.py::test_reaching_time_below_t_max"),
    _e("27", r"c_3, c_4, V_0", "constants of the bound", "studies.bounds.reaching_time_bound",
       "unit/studies/test_bounds.py::test_reaching_bound_fields_and_monotonicity"),
    _e("28", r"\lVert s\rVert \le \sqrt{2/k_r'}\,[\dots]", "envelope of the switching function (corrected)", "studies.bounds.reaching_envelope",
       "unit/studies/test_bounds.py::test_norm_s_below_corrected_envelope unit/studies/test_bounds.py::test_envelope_as_printed_fails_at_t0"),
    _e("29", r"\tfrac12 k_r'\lVert s\rVert^2 \le V \le \tfrac12 k_r''\lVert s\rVert^2", "eigenvalue bounds of V (corrected)", "studies.bounds.inertia_bounds",
       "unit/studies/test_bounds.py::test_bounds_hold_on_visited_states"),
    _e("30", r"\dot V = s^T[T - Y\beta - \tilde F - Bf]", "dV/dt along the plant", "model.reduced.reduced_regressor",
       "unit/control/test_vsc.py::test_lyapunov_derivative_identity_30"),
    _e("31", r"\dot V \le -c_3 V - c_4\sqrt V", "bound of dV/dt", "control.vsc.vsc_torque", "unit/control/test_vsc.py::test_lyapunov_bound_31"),
    _e("32", r"\sqrt V & \le (\sqrt{V_0} + \tfrac{c_4}{c_3})e^{-c_3 t/2} - \tfrac{c_4}{c_3}", "bound of the square root of V", "studies.bounds.reaching_envelope",
       "unit/studies/test_bounds.py::test_t_max_solves_the_comparison_equation"),
    _e("33", r"\tau = Y\hat\beta & - J_q^T[Rs + \epsilon\,\mathrm{sgn}(s) + T_d - Bf]", "the VSC law in joint space", "control.vsc.vsc_torque",
       "unit/control/test_vsc.py::test_torque_equals_joint_space_form_33"),
    _e("34", r"M_i, C_i, G_i", "dynamics of one arm, entry by entry", "model.arm.arm_dynamics checks.eq34.compare_with_paper",
       "unit/checks/test_symbolic.py::test_eq34_matches_lagrange_entry_by_entry unit/checks/test_symbolic.py::test_arm_dynamics_against_lagrange"),
    _e("35", r"\beta_i", "base parameters of one arm", "model.params.arm_beta",
       "unit/model/test_params.py::test_beta_of_35_with_the_paper_links unit/checks/test_symbolic.py::test_beta_paper_values"),
    _e("36", r"M_0, G_0, \tilde f_0", "object dynamics of the scenario", "model.closed_chain.object_dynamics",
       "unit/model/test_closed_chain.py::test_object_model_36"),
    _e("37", r"\Phi_0(p) = \sqrt{x^2 + y^2} - d_3", "circle and contact force of the scenario",
       "model.closed_chain.surface_constraint model.closed_chain.surface_jacobian",
       "unit/model/test_closed_chain.py::test_surface_jacobians"),
    _e("38", r"x_d(t),\ \theta_d(t),\ f_{nd}(t)", "desired motion and forces", "sim.scenario.desired_motion sim.scenario.desired_force",
       "unit/sim/test_scenario.py::test_desired_trajectory_derivatives_and_tangent_angle"),
)
# fmt: on


def _typeset(formula: str) -> str:
    """``a,\\ b`` -> ``$a$, $b$`` and ``a & b`` -> ``$a$ $b$``: inline math does not wrap, its
    parts can."""
    return ", ".join(
        " ".join(f"${piece.strip()}$" for piece in part.split("&"))
        for part in formula.split(r",\ ")
    )


def as_markdown() -> str:
    """The map as a MyST list table (class ``eqmap``): the equation number (a link to the
    equation in its chapter), the typeset equation and what it is, the functions (links to the
    API reference) and the tests."""
    rows = [
        "```{list-table}",
        ":header-rows: 1",
        ":class: eqmap",
        ":widths: 7 37 25 31",
        "",
        "* - Eq.",
        "  - Equation",
        "  - Implemented by",
        "  - Checked by",
    ]
    for e in EQUATIONS:
        funcs = ", ".join(f"{{py:obj}}`{f} <dualarm.{f}>`" for f in e.functions)
        tests = ", ".join(f"`{t}`" for t in e.tests)
        rows += [
            f"* - {{eq}}`eq-{e.number}`",
            f"  - {_typeset(e.formula)}",
            "",
            f"    {e.what}",
            f"  - {funcs}",
            f"  - {tests}",
        ]
    rows.append("```")
    return "\n".join(rows)
