"""Robustness: the checks accept the worked answers and reject typical wrong ones."""

from types import SimpleNamespace

import numpy as np
import pytest

from dualarm.model.params import Uncertainty
from dualarm.teaching import robustness_checks as rb
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


def test_monte_carlo_margin():

    mc = SimpleNamespace(worst_ratio=0.483)
    assert rb.check_monte_carlo_margin(0.517, mc)
    assert not rb.check_monte_carlo_margin(0.483, mc)
    assert not rb.check_monte_carlo_margin(1.2, mc)
    assert rb.check_monte_carlo_margin(0.52, mc)  # two decimals
    assert "per cent" in rb.check_monte_carlo_margin(51.7, mc).message
    assert "used fraction" in rb.check_monte_carlo_margin(0.48, mc).message


def test_tool_uncertainty_by_hand():
    # beta_i - beta_hat_i = [9.52, 3.02, 0.22, 7, 3, 0.1]; a 2 kg tool at l_ic3 = 0.1 m adds
    # 2 [0.1^2 + 1 + 1, 0.1^2 + 1, 0.1^2, 1, 1, 0.1]
    by_hand = np.array([9.52, 3.02, 0.22, 7, 3, 0.1]) + 2 * np.array([2.01, 1.01, 0.01, 1, 1, 0.1])
    assert rb.tool_uncertainty() == pytest.approx(by_hand)


def test_check_tool_uncertainty():
    right = rb.tool_uncertainty()
    assert_right(rb.check_tool_uncertainty(right))
    paper = rb.check_tool_uncertainty(Uncertainty().delta_beta_arm)
    assert_wrong(paper)
    # the entries of the paper's box that the tool's mass makes too small, and only those
    short = np.asarray(Uncertainty().delta_beta_arm) < right * (1 - 1e-3)
    assert short.any() and not short.all()
    for k in range(6):
        assert (f"delta_beta_i{k + 1}" in paper.message) == short[k], paper.message
    assert_wrong(rb.check_tool_uncertainty(2 * np.array([2.01, 1.01, 0.01, 1, 1, 0.1])))
    assert_wrong(rb.check_tool_uncertainty(np.asarray(Uncertainty().delta_beta_arm) + right - 9.0))
    too_wide = np.asarray(Uncertainty().delta_beta_arm) * 1.5
    assert_wrong(rb.check_tool_uncertainty(too_wide))
    assert_wrong(rb.check_tool_uncertainty(right[:5]))
    assert_unanswered(rb.check_tool_uncertainty(None))


def test_runs_for_rate():
    # (0.99)^n < 0.05 needs n > ln 0.05 / ln 0.99 = 298.07: 299 draws
    assert 0.99**299 < 0.05 < 0.99**298
    assert_right(rb.check_runs_for_rate(299))
    assert_wrong(rb.check_runs_for_rate(298))
    assert_wrong(rb.check_runs_for_rate(100))
    assert "rule of three" in rb.check_runs_for_rate(300).message  # enough, not the fewest
    assert "not the fewest" in rb.check_runs_for_rate(1000).message
    assert_wrong(rb.check_runs_for_rate(95))
    assert_wrong(rb.check_runs_for_rate(299.5))
    assert_right(rb.check_runs_for_rate(59, rate=0.05))  # 0.95^59 = 0.0485
    assert_unanswered(rb.check_runs_for_rate(None))
