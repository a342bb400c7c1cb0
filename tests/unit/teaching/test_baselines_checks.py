"""The baselines' exercise checks accept the worked answers and reject the typical slips; the
design check agrees with direct simulations."""

from math import sqrt
from types import SimpleNamespace

import numpy as np
import pytest

from dualarm import paper_scenario, simulate
from dualarm.studies.bounds import ultimate_bound
from dualarm.studies.montecarlo import precision_ratio
from dualarm.teaching import baselines_checks as bc
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


def test_robust_terms_factor():
    figures = {
        k: SimpleNamespace(e_x=v)
        for k, v in (("nominal", 0.011), ("vsc", 0.002), ("exact", 0.001), ("hybrid", 0.0002))
    }
    assert_right(bc.check_robust_terms_factor(5.5, figures))
    assert_wrong(bc.check_robust_terms_factor(1 / 5.5, figures))
    assert_wrong(bc.check_robust_terms_factor(55.0, figures))  # against the hybrid
    assert_wrong(bc.check_robust_terms_factor(3.0, figures))
    assert_wrong(bc.check_robust_terms_factor(5.5, None))
    assert_unanswered(bc.check_robust_terms_factor(None, figures))


@pytest.fixture(scope="module")
def ub():
    return ultimate_bound(simulate(paper_scenario(), 1.0))


def test_nominal_ball_gain_by_hand(ub):
    w = np.linalg.norm(ub.dT_max)
    right = sqrt(ub.k_hi / ub.k_lo) * w / ub.box_radius
    assert bc.nominal_ball_gain(ub) == pytest.approx(right)
    assert right > 16 * 1000.0  # beyond what the sampled loop takes
    assert_right(bc.check_nominal_ball_gain(right, ub))
    assert_wrong(bc.check_nominal_ball_gain(w / ub.box_radius, ub))
    assert_wrong(bc.check_nominal_ball_gain(ub.k_hi / ub.k_lo * w / ub.box_radius, ub))
    assert_wrong(
        bc.check_nominal_ball_gain(sqrt(ub.k_hi / ub.k_lo) * ub.dT_max.sum() / ub.box_radius, ub)
    )
    assert_wrong(bc.check_nominal_ball_gain(right, "ub"))
    by_max = sqrt(ub.k_hi / ub.k_lo) * ub.dT_max.max() / ub.box_radius
    largest = bc.check_nominal_ball_gain(by_max, ub)
    assert "largest entry" in largest.message
    assert "factor on the paper's" in bc.check_nominal_ball_gain(right / ub.lam_R, ub).message
    assert f"{bc.NOMINAL_R_LIMIT:g} times" in bc.check_nominal_ball_gain(right, ub).message
    assert_unanswered(bc.check_nominal_ball_gain(None, ub))


def test_nominal_gain_design_agrees_with_simulation():
    assert_right(bc.check_nominal_gain_design(6.0))
    assert precision_ratio(bc.nominal_run(6.0)) <= 1.0
    assert_wrong(bc.check_nominal_gain_design(2.0))  # misses the precision
    assert precision_ratio(bc.nominal_run(2.0)) > 1.0
    assert_wrong(bc.check_nominal_gain_design(bc.NOMINAL_R_LIMIT))  # the sampled loop diverges
    assert not bc.nominal_run(bc.NOMINAL_R_LIMIT).success
    assert_wrong(bc.check_nominal_gain_design(-1.0))
    assert_unanswered(bc.check_nominal_gain_design(None))
