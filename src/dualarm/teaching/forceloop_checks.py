"""Self-checks for the exercises on the sampled force loop: the limit on K_f, the fastest K_f, a
slower sampling and a force sensor one sample late.

Where the answer is a design (a gain), the check simulates it over a short run of the paper's
task; where it is a derived number, the check computes it another way than the worked solution
does (a numerical minimisation, a bisection, a companion matrix) and compares.
"""

from __future__ import annotations

from dataclasses import replace
from math import isclose, log

import numpy as np
from scipy.optimize import minimize_scalar

from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.bounds import path_configurations
from dualarm.studies.forceloop import force_loop, force_loop_along
from dualarm.teaching.exercises import CheckResult, as_float, misconception, no_answer

__all__ = [
    "start_pose",
    "check_kf_limit",
    "sampled_force_gain_limit",
    "check_force_gain_for_sampling",
    "fastest_force_gain",
    "check_fastest_force_gain",
    "DELAYED_USES",
    "delayed_force_gain_limit",
    "check_delayed_force_limits",
    "DELAYED_CONTRACTION_SPEC",
    "delayed_error_roots",
    "check_delayed_retune",
    "check_slow_mode_decay",
]


def start_pose(scenario=None):
    """(scenario, q): the scenario (default the paper's) and its start pose on the path."""

    sc = paper_scenario() if scenario is None else scenario
    return sc, path_configurations(sc, n=3)[0]


def check_kf_limit(answer) -> CheckResult:
    """The largest k such that K_f = k I keeps the sampled force loop convergent at
    the start pose, k < min_j 2 Re(lambda_j) / ``|lambda_j|^2`` over the eigenvalues of S-hat.
    Tolerance 1 % relative."""
    k = as_float(answer, "a number: the limit of k (1/kg)")
    if isinstance(k, CheckResult):
        return k

    sc, q = start_pose()
    expected = force_loop(sc, q).kf_limit
    lam_max = float(np.max(np.linalg.eigvals(force_loop(sc, q).S_hat).real))
    if isclose(k, expected, rel_tol=1e-2):
        return CheckResult(
            True, f"k < {expected:.4f}: the paper's K_f = 0.02 uses {0.02 / expected:.0%} of it."
        )
    if isclose(k, 1.0 / lam_max, rel_tol=1e-2):
        return CheckResult(
            False,
            "That is 1 / lambda_max (a deadbeat fastest mode), not the "
            "stability limit: |1 - k lambda| < 1 allows k lambda up to 2.",
        )
    if isclose(k, lam_max / 2.0, rel_tol=1e-2):
        return CheckResult(False, "Inverted: the limit is 2 / lambda_max, not lambda_max / 2.")
    return CheckResult(
        False, f"{k:.4g} is not it. Take the eigenvalues of force_loop(sc, q).S_hat."
    )


def sampled_force_gain_limit(Ts: float = 2e-3) -> float:
    """The largest k of K_f = k I that the force-loop map of :mod:`dualarm.studies.forceloop`
    predicts
    along the whole path of the paper's scenario with control period ``Ts``."""

    sc = replace(paper_scenario(), Ts=Ts)
    return force_loop_along(sc, path_configurations(sc, n=21))["kf_limit_min"]


def _run_with_kf(k: float, Ts: float, t_final: float):

    sc = paper_scenario()
    return simulate(replace(sc, Ts=Ts, gains=replace(sc.gains, Kf=(k,) * 4)), t_final)


def check_force_gain_for_sampling(k_predicted, k_chosen, Ts: float = 2e-3) -> CheckResult:
    """For the control period ``Ts`` (default 2 ms): ``k_predicted``, the largest k of K_f = k I
    that the force-loop map allows along the path (tolerance 2 %), and ``k_chosen``, a k with
    which the simulated run converges over 2 s while using at least 60 % of that limit."""
    if k_predicted is None or k_chosen is None:
        return no_answer("two numbers: the predicted limit of k and your chosen k (1/kg)")
    kp = as_float(k_predicted, "a number: the predicted limit of k (1/kg)")
    if isinstance(kp, CheckResult):
        return kp
    kc = as_float(k_chosen, "a number: your chosen k (1/kg)")
    if isinstance(kc, CheckResult):
        return kc
    limit = sampled_force_gain_limit(Ts)
    ratio = Ts / 1e-3
    if not isclose(kp, limit, rel_tol=2e-2):
        if ratio != 1.0 and (
            isclose(kp, limit / ratio, rel_tol=2e-2) or isclose(kp, limit * ratio, rel_tol=2e-2)
        ):
            return CheckResult(
                False,
                "The map f(t_k+) - f* = (I - S_hat K_f)(f(t_k-) - f*) holds per sample and "
                "contains no T_s: the predicted limit does not scale with T_s.",
            )
        return CheckResult(
            False,
            f"{kp:.4g} is not the predicted limit: take min over the path of "
            "force_loop(...).kf_limit (force_loop_along(...)['kf_limit_min']).",
        )
    if kc <= 0.0:
        return CheckResult(False, "k must be positive.")
    if kc < 0.6 * limit:
        return CheckResult(
            False,
            f"k = {kc:.4g} uses only {kc / limit:.0%} of the predicted limit: the exercise "
            "asks for a k of at least 60 % of it that the simulation confirms.",
        )
    run = _run_with_kf(kc, Ts, 2.0)
    if not run.success:
        return CheckResult(
            False,
            f"With k = {kc:.4g} ({kc / limit:.0%} of the prediction) the simulated loop "
            f"diverges at Ts = {Ts * 1e3:g} ms ({run.message}): the linear map leaves out the "
            "integrator in s_f over the held sample, whose h G_f term lowers the limit as T_s "
            "grows (chapter 10), T_d's dependence on f and the motion the force pulls along; "
            "keep a margin.",
        )
    return CheckResult(
        True,
        f"Predicted limit {limit:.4f} (the same for every T_s); k = {kc:.4g} "
        f"({kc / limit:.0%} of it) converges in the simulation at Ts = {Ts * 1e3:g} ms.",
    )


def fastest_force_gain(scenario=None) -> tuple[float, float]:
    """The k of K_f = k I that minimises the spectral radius of Gamma = I - S_hat k at the start
    pose, and that radius, by a bounded numerical minimisation over 0 < k < the K_f limit."""

    sc, q = start_pose(scenario)
    S = force_loop(sc, q).S_hat

    def rho(k: float) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(np.eye(4) - k * S))))

    hi = force_loop(sc, q).kf_limit
    res = minimize_scalar(rho, bounds=(1e-9, hi), method="bounded", options={"xatol": 1e-10})
    return float(res.x), float(res.fun)


def check_fastest_force_gain(k_star, rho_star) -> CheckResult:
    """The k of K_f = k I for the fastest force loop at the start pose (tolerance 1 %: two
    figures are right) and its per-sample contraction rho (tolerance 3e-3: two decimals)."""
    if k_star is None or rho_star is None:
        return no_answer("two numbers: k* (1/kg) and the contraction rho*")
    k = as_float(k_star, "a number: k* (1/kg)")
    if isinstance(k, CheckResult):
        return k
    r = as_float(rho_star, "a number: rho*")
    if isinstance(r, CheckResult):
        return r

    sc, q = start_pose()
    lam = np.sort(np.linalg.eigvals(force_loop(sc, q).S_hat).real)
    e_k, e_r = fastest_force_gain()
    if not isclose(k, e_k, rel_tol=1e-2):
        wrongs = (
            (
                1.0 / lam[-1],
                "1/lambda_max kills the fastest mode but leaves the slowest at "
                "1 - lambda_min/lambda_max",
            ),
            (2.0 / lam[-1], "2/lambda_max is the stability limit, where rho = 1"),
            (
                1.0 / lam[0],
                "1/lambda_min kills the slowest mode, but 1 - lambda_max/lambda_min "
                "is far outside the unit circle",
            ),
        )
        why = misconception(k, e_k, wrongs, rel_tol=5e-3)
        if why is not None:
            return CheckResult(False, f"{why}. Balance |1 - k lambda_min| = |1 - k lambda_max|.")
        return CheckResult(False, f"k = {k:.4g} is not the minimiser of max_j |1 - k lambda_j|.")
    if not isclose(r, e_r, abs_tol=3e-3):
        return CheckResult(False, f"k* is right; rho* = {r:.4g} is not max_j |1 - k* lambda_j|.")
    return CheckResult(
        True,
        f"k* = {e_k:.4f} 1/kg, rho* = {e_r:.4f} = (kappa - 1)/(kappa + 1) with kappa = "
        f"{lam[-1] / lam[0]:.1f}: even the best K_f = k I leaves a slow force mode.",
    )


#: The uses of the measured force that a sensor one sample late delays, for
#: :func:`delayed_force_gain_limit`: "both" (the "+ B f" feedthrough and the force error e_f of
#: r_eq''), "error" (only e_f; the feedthrough has the current force) or "feedthrough" (only
#: "+ B f").
DELAYED_USES = ("both", "error", "feedthrough")


def _delayed_map(S: np.ndarray, k: float, delayed: str) -> np.ndarray:
    """The companion matrix of the delayed force recursion on (e_k, e_{k-1}) (8 x 8).

    The force the new torque produces is f = f_B - S K_f (f_e - f_d) + c, with f_B the force the
    feedthrough "+ B f" uses and f_e the one in e_f; with e = f - f* that is
    e_{k+1} = e_B - k S e_E, where each of e_B, e_E is e_k (current) or e_{k-1} (one sample old).
    """
    n = S.shape[0]
    I, Z, KS = np.eye(n), np.zeros((n, n)), k * S
    top = {"both": (Z, I - KS), "error": (I, -KS), "feedthrough": (-KS, I)}[delayed]
    return np.block([[top[0], top[1]], [I, Z]])


def delayed_force_gain_limit(scenario=None, delayed: str = "error") -> float:
    """Largest k of K_f = k I for which the sampled force loop converges at the start pose when
    the force measured at t_k reaches the controller only at t_{k+1}, for the uses of it that
    are delayed (:data:`DELAYED_USES`):

    * ``"both"``: e_{k+1} = (I - S_hat K_f) e_{k-1}, two interleaved copies of the undelayed
      loop: the same limit 2 / lambda_max (for real eigenvalues);
    * ``"error"``: e_{k+1} = e_k - S_hat K_f e_{k-1}: the roots of z^2 - z + k lambda stay inside
      the unit circle while k lambda < 1, half the room;
    * ``"feedthrough"``: e_{k+1} = e_{k-1} - S_hat K_f e_k: the roots of z^2 + k lambda z - 1 have
      the product -1, so no k > 0 converges (returns 0.0).

    Computed from the spectral radius of the companion matrix, scanned up to twice the
    undelayed limit and then bisected (an independent route from the formulas above).
    """
    if delayed not in DELAYED_USES:
        raise ValueError(f"delayed must be one of {DELAYED_USES}, got {delayed!r}")
    sc, q = start_pose(scenario)
    S = force_loop(sc, q).S_hat

    def stable(k: float) -> bool:
        return float(np.max(np.abs(np.linalg.eigvals(_delayed_map(S, k, delayed))))) < 1.0 - 1e-12

    ks = np.linspace(0.0, 2.0 * force_loop(sc, q).kf_limit, 401)[1:]
    ok = np.array([stable(k) for k in ks])
    if not ok.any():
        return 0.0
    if ok.all():
        raise ValueError("no delayed-loop limit below twice the undelayed one")
    i = int(np.argmin(ok))
    lo, hi = (ks[i - 1] if i > 0 else 0.0), ks[i]
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return float(lo)


def check_delayed_force_limits(k_both, k_error) -> CheckResult:
    """The K_f = k I limits at the start pose when the force reaches the controller one sample
    late: ``k_both`` when both uses of the measured force are delayed, ``k_error`` when only the
    force error e_f is (the feedthrough "+ B f" has the current force). Tolerance 1 % each."""
    if k_both is None or k_error is None:
        return no_answer("two numbers in 1/kg: the limit with both uses delayed, and with e_f only")
    a = as_float(k_both, "a number: the limit of k with both uses delayed (1/kg)")
    if isinstance(a, CheckResult):
        return a
    b = as_float(k_error, "a number: the limit of k with only e_f delayed (1/kg)")
    if isinstance(b, CheckResult):
        return b
    sc, q = start_pose()
    lam_max = float(np.max(np.linalg.eigvals(force_loop(sc, q).S_hat).real))
    both, error = delayed_force_gain_limit(delayed="both"), delayed_force_gain_limit()
    if isclose(a, error, rel_tol=1e-2) and isclose(b, both, rel_tol=1e-2):
        return CheckResult(False, "Swapped: which variant keeps the loop of the undelayed law?")
    if not isclose(a, both, rel_tol=1e-2):
        if isclose(a, error, rel_tol=1e-2):
            why = (
                "With both uses one sample old, f(t_k+) - f* = Gamma (f(t_{k-1}-) - f*): the "
                "same Gamma, applied every other sample. Where do the roots of z^2 = gamma lie?"
            )
        else:
            why = (
                f"{a:.4g} is not it: write e_{{k+1}} in terms of e_{{k-1}} when both uses get "
                "f_{k-1}."
            )
        return CheckResult(False, why)
    if not isclose(b, error, rel_tol=1e-2):
        if isclose(b, both, rel_tol=1e-2):
            why = (
                "That is the limit without the delay. With e_f old and the feedthrough current "
                "the recursion is of second order, z^2 - z + k lambda = 0: where do its roots "
                "leave the unit circle?"
            )
        elif isclose(b, 0.25 / lam_max, rel_tol=1e-2):
            why = (
                "1/(4 lambda_max) is where the fastest mode turns oscillatory (complex roots); "
                "the limit is where they leave the unit circle."
            )
        else:
            why = (
                f"{b:.4g} is not it: for each eigenvalue lambda of S_hat the roots of "
                "z^2 - z + k lambda = 0 must lie inside the unit circle."
            )
        return CheckResult(False, why)
    return CheckResult(
        True,
        f"k < {both:.4f} 1/kg with both uses delayed (the undelayed limit: the loop just runs "
        f"at half the rate) and k < {error:.4f} with only e_f delayed (half the room); the "
        f"paper's 0.02 converges in both ({0.02 / error:.0%} of the tighter one).",
    )


#: The per-sample contraction the retuned delayed loop must reach (its slowest mode).
DELAYED_CONTRACTION_SPEC = 0.996


def delayed_error_roots(k: float, scenario=None) -> np.ndarray:
    """The eight roots of the loop with only e_f one sample late, e_{k+1} = e_k - k S_hat e_{k-1},
    at the start pose: the eigenvalues of its companion matrix."""
    sc, q = start_pose(scenario)
    return np.linalg.eigvals(_delayed_map(force_loop(sc, q).S_hat, k, "error"))


def check_delayed_retune(answer) -> CheckResult:
    """A k of K_f = k I (1/kg) for the loop with only e_f one sample late such that no mode
    oscillates from sample to sample (all eight roots real and positive) and the slowest mode
    contracts by at most :data:`DELAYED_CONTRACTION_SPEC` per sample, at the start pose. Any k
    that meets the specification is right."""
    k = as_float(answer, "a number: k in 1/kg")
    if isinstance(k, CheckResult):
        return k
    if k <= 0.0:
        return CheckResult(False, "k must be > 0.")
    z = delayed_error_roots(k)
    radius = float(np.max(np.abs(z)))
    oscillating = bool(np.any(np.abs(z.imag) > 1e-9) or np.any(z.real <= 0.0))
    if radius >= 1.0:
        return CheckResult(
            False, f"With k = {k:.4g} the delayed loop diverges (|z| = {radius:.4f})."
        )
    if oscillating:
        return CheckResult(
            False,
            f"With k = {k:.4g} a mode oscillates (complex roots, |z| = {radius:.4f}): for real "
            "roots of z^2 - z + k lambda, k lambda must stay at most 1/4 for every lambda.",
        )
    if radius > DELAYED_CONTRACTION_SPEC:
        return CheckResult(
            False,
            f"No mode oscillates, but the slowest contracts by only {radius:.5f} per sample "
            f"> {DELAYED_CONTRACTION_SPEC}: a larger k speeds it up, as long as "
            "k lambda_max <= 1/4.",
        )
    return CheckResult(
        True,
        f"k = {k:.4g}: all roots real, the slowest mode contracts by {radius:.5f} per sample "
        f"(<= {DELAYED_CONTRACTION_SPEC}); the paper's 0.02 would make the fast modes oscillate.",
    )


def check_slow_mode_decay(samples) -> CheckResult:
    """The number of samples after which the slowest mode of the undelayed force loop at the
    start pose, contracting by rho = force_loop(...).contraction per sample, has decayed to 1 % of
    its start: ln 0.01 / ln rho (tolerance 1.5 %: rho rounded to three figures, or ln rho taken as
    rho - 1, give answers within it)."""
    n = as_float(samples, "a number of samples")
    if isinstance(n, CheckResult):
        return n
    sc, q = start_pose()
    rho = force_loop(sc, q).contraction
    exact = log(0.01) / log(rho)
    if isclose(n, exact, rel_tol=1.5e-2):
        return CheckResult(
            True,
            f"rho = {rho:.5f}: rho^n = 0.01 at n = ln 0.01 / ln rho = {exact:.1f} samples, "
            f"{exact * sc.Ts * 1e3:.0f} ms at T_s = {sc.Ts * 1e3:g} ms, by Gamma alone (the "
            "measured recursion contracts faster: chapter 07).",
        )
    if isclose(n, exact * sc.Ts, rel_tol=1e-2):
        return CheckResult(False, "That is in seconds; the question asks for samples.")
    if isclose(n, -1.0 / log(rho), rel_tol=2e-2):
        return CheckResult(False, "That is the time constant (1/e); the question asks for 1 %.")
    return CheckResult(False, f"{n:.4g} is not it: solve rho^n = 0.01 with rho = {rho:.5f}.")
