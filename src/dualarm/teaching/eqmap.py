# ruff: noqa: E501  (a data table: one equation per entry reads better unwrapped)
"""Equation -> code -> test map for every numbered equation of the paper, (1)-(38).

Each entry names the functions (dotted paths inside :mod:`dualarm`) that implement the equation
and the tests (``file::test``) that check it against an independent computation. The test suite
(``tests/test_eqmap.py``) verifies that every function and every test named here exists, so the
map cannot silently go stale. The book renders it as a table (:func:`as_markdown`).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from dualarm.teaching.apiref import label

__all__ = ["Entry", "EQUATIONS", "resolve", "as_markdown"]


@dataclass(frozen=True)
class Entry:
    """One equation of the paper: what it is, where it is implemented and where it is tested."""

    number: str
    what: str
    functions: tuple[str, ...]
    tests: tuple[str, ...]


def _e(number, what, functions, tests):
    return Entry(number, what, tuple(functions.split()), tuple(tests.split()))


# One entry per equation, kept as a table (not reformatted).
# fmt: off
EQUATIONS: tuple[Entry, ...] = (
    _e("1", "dynamics of robot i with the grasp wrench",
       "arm.arm_dynamics checks.threebody.threebody_system",
       "test_threebody.py::test_three_body_residuals_at_round_off"),
    _e("2", "dynamics of the object",
       "closed_chain.object_dynamics checks.threebody.threebody_system",
       "test_threebody.py::test_three_body_equals_joint_space test_closed_chain.py::test_object_model_36"),
    _e("3", "F_ei = L_i^T F_i", "closed_chain.grasp_jacobian checks.threebody.threebody_solve",
       "test_threebody.py::test_three_body_equals_joint_space"),
    _e("4", "L_i, object velocity from the hand velocity", "closed_chain.grasp_jacobian",
       "test_closed_chain.py::test_l_matrices"),
    _e("5", "closure: p = Phi_i(q_i), A_i, Adot_i",
       "closed_chain.object_pose_from_arm closed_chain.grasp_jacobian closed_chain.grasp_jacobian_dot",
       "test_closed_chain.py::test_object_pose_from_each_robot_is_the_world_pose "
       "test_closed_chain.py::test_grasp_jacobians_against_finite_differences"),
    _e("6", "regressor of one arm and of the object", "arm.arm_regressor closed_chain.object_regressor",
       "test_arm.py::test_regressor_identity_6 test_closed_chain.py::test_object_regressor"),
    _e("7", "bounds of the modelling errors", "params.Uncertainty",
       "test_params.py::test_paper_estimates_satisfy_the_bounds_of_7 test_vsc.py::test_lyapunov_bound_31"),
    _e("8", "environment constraint Phi_0(p) = 0", "closed_chain.surface_constraint",
       "test_closed_chain.py::test_phi_vanishes_on_manifold_states"),
    _e("9", "contact force F_c = J_c^T f_n", "closed_chain.surface_jacobian closed_chain.surface_jacobian_dot",
       "test_closed_chain.py::test_surface_jacobians test_plant.py::test_multipliers_are_the_physical_forces"),
    _e("10", "internal force", "closed_chain.internal_force",
       "test_closed_chain.py::test_internal_force_10 test_threebody.py::test_three_body_equals_joint_space"),
    _e("11", "F_1, F_2 from the object dynamics", "checks.threebody.threebody_solve",
       "test_threebody.py::test_three_body_equals_joint_space"),
    _e("12", "joint-space model of the closed chain", "plant.constrained_accelerations",
       "test_plant.py::test_kkt_solution_satisfies_12_and_the_constraint "
       "test_threebody.py::test_three_body_equals_joint_space"),
    _e("13", "M, C, G, D, f~ of the chain",
       "closed_chain.chain_dynamics closed_chain.constraint_jacobian closed_chain.disturbance_torque",
       "test_closed_chain.py::test_chain_inertia_spd_and_kinetic_energy test_closed_chain.py::test_d_is_dphi_dq "
       "test_closed_chain.py::test_disturbance_torque_by_virtual_power"),
    _e("14", "constraints Phi(q) = 0", "closed_chain.constraints closed_chain.constraint_drift",
       "test_closed_chain.py::test_phi_vanishes_on_manifold_states "
       "test_closed_chain.py::test_ddot_qd_against_finite_differences"),
    _e("15", "regressor of the chain", "closed_chain.chain_regressor",
       "test_closed_chain.py::test_chain_regressor_identity_15"),
    _e("16", "equivalent object motion of each arm", "closed_chain.chain_regressor",
       "test_closed_chain.py::test_chain_regressor_identity_15"),
    _e("17", "r = [Phi; Psi], J_q", "reduced.generalized_coordinates reduced.transformation_jacobian "
       "reduced.transformation_jacobian_inverse",
       "test_reduced.py::test_jp_and_jq_against_finite_differences test_reduced.py::test_closed_form_inverse"),
    _e("18", "model in r coordinates", "reduced.reduced_dynamics",
       "test_reduced.py::test_transformed_equation_18"),
    _e("19", "H, C_r, G_r, F~, T", "reduced.reduced_dynamics reduced.reduced_disturbance",
       "test_reduced.py::test_h_symmetric_positive_definite test_reduced.py::test_hdot_minus_2cr_skew"),
    _e("20", "regressor in r coordinates", "reduced.reduced_regressor",
       "test_reduced.py::test_reduced_regressor_identity_20"),
    _e("21", "q_eq', q_eq'' from r_eq', r_eq''", "reduced.reduced_regressor",
       "test_reduced.py::test_reduced_regressor_identity_20 test_vsc.py::test_torque_equals_joint_space_form_33"),
    _e("22", "switching function", "vsc.switching_function",
       "test_vsc.py::test_switching_function_is_rdot_minus_rdot_eq"),
    _e("23", "sliding mode", "vsc.switching_function",
       "test_simulate.py::test_switching_function_stays_in_boundary_layer "
       "test_simulate.py::test_force_tracking_from_integral_bound"),
    _e("24", "the VSC law in r coordinates", "vsc.equivalent_velocities vsc.control_torque",
       "test_vsc.py::test_torque_equals_joint_space_form_33 test_vsc.py::test_lyapunov_bound_31"),
    _e("25", "T_d, delta T, delta f-bar", "vsc.uncertainty_bound vsc.disturbance_bound vsc.switching_term",
       "test_vsc.py::test_lyapunov_bound_31 test_vsc.py::test_switching_term_sat_and_sgn"),
    _e("26", "reaching-time bound t_max", "bounds.reaching_time_bound",
       "test_bounds.py::test_t_max_solves_the_comparison_equation test_bounds.py::test_reaching_time_below_t_max"),
    _e("27", "c3, c4, V0", "bounds.reaching_time_bound",
       "test_bounds.py::test_reaching_bound_fields_and_monotonicity"),
    _e("28", "envelope of ||s|| (corrected)", "bounds.reaching_envelope",
       "test_bounds.py::test_norm_s_below_corrected_envelope test_bounds.py::test_envelope_as_printed_fails_at_t0"),
    _e("29", "eigenvalue bounds of V (corrected)", "bounds.inertia_bounds",
       "test_bounds.py::test_bounds_hold_on_visited_states"),
    _e("30", "dV/dt along the plant", "reduced.reduced_regressor",
       "test_vsc.py::test_lyapunov_derivative_identity_30"),
    _e("31", "dV/dt bound", "vsc.control_torque", "test_vsc.py::test_lyapunov_bound_31"),
    _e("32", "sqrt(V) bound", "bounds.reaching_envelope",
       "test_bounds.py::test_t_max_solves_the_comparison_equation"),
    _e("33", "the VSC law in joint space", "vsc.control_torque",
       "test_vsc.py::test_torque_equals_joint_space_form_33"),
    _e("34", "M, C, G of one arm", "arm.arm_dynamics checks.symbolic.compare_with_paper",
       "test_symbolic.py::test_eq34_matches_lagrange_entry_by_entry test_symbolic.py::test_arm_dynamics_against_lagrange"),
    _e("35", "base parameters beta_i", "params.arm_beta",
       "test_params.py::test_beta_of_35_with_the_paper_links test_symbolic.py::test_beta_paper_values"),
    _e("36", "object dynamics of the scenario", "closed_chain.object_dynamics",
       "test_closed_chain.py::test_object_model_36"),
    _e("37", "circle and contact force of the scenario",
       "closed_chain.surface_constraint closed_chain.surface_jacobian",
       "test_closed_chain.py::test_surface_jacobians"),
    _e("38", "desired motion and forces", "scenario.desired_motion scenario.desired_force",
       "test_scenario.py::test_desired_trajectory_derivatives_and_tangent_angle"),
)
# fmt: on


def resolve(path: str):
    """The object named by ``module.name`` inside :mod:`dualarm`."""
    module, _, name = path.rpartition(".")
    return getattr(importlib.import_module(f"dualarm.{module}"), name)


def as_markdown() -> str:
    """The map as a MyST Markdown table: equation, what it is, functions (linked to their
    entries in the API reference), tests."""

    rows = ["| Eq. | What | Implemented by | Checked by |", "|---|---|---|---|"]
    for e in EQUATIONS:
        funcs = ", ".join(f"{{ref}}`dualarm.{f} <{label(*f.rsplit('.', 1))}>`" for f in e.functions)
        tests = ", ".join(f"`{t}`" for t in e.tests)
        rows.append(f"| ({e.number}) | {e.what} | {funcs} | {tests} |")
    return "\n".join(rows)
