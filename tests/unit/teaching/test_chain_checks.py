"""The closed chain and the coordinates r: the checks accept the worked answers and reject typical
wrong ones."""

import numpy as np
import pytest

from dualarm import paper_scenario
from dualarm.model.closed_chain import internal_force
from dualarm.model.params import System
from dualarm.model.plant import manifold_state
from dualarm.model.reduced import transformation_jacobian
from dualarm.studies.bounds import inertia_bounds
from dualarm.teaching import chain_checks as cc
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


def test_static_grasp():
    # weight 20 * 9.8 = 196 N, the disc pushes up 50 N, shared half and half
    assert_right(cc.check_static_grasp([0, 73, 0]))
    assert_right(cc.check_static_grasp([0, 73, 0], [0, 73, 0]))
    assert_wrong(cc.check_static_grasp([0, 123, 0]))  # contact sign flipped
    assert_wrong(cc.check_static_grasp([0, 98, 0]))  # contact force forgotten
    assert_wrong(cc.check_static_grasp([0, 73, 0], [0, -73, 0]))
    assert_wrong(cc.check_static_grasp(None))


def test_static_grasp_squeeze():
    fi = (10.0, 0.0, 0.0)
    assert_right(cc.check_static_grasp([10, 73, 0], [-10, 73, 0], f_int=fi))
    assert_wrong(cc.check_static_grasp([10, 73, 0], [10, 73, 0], f_int=fi))
    assert_wrong(cc.check_static_grasp([5, 73, 0], [-5, 73, 0], f_int=fi))


def test_closed_chain_dof():
    assert_right(cc.check_closed_chain_dof(4))
    assert_right(cc.check_closed_chain_dof(2, n1=3, n2=3))
    assert_wrong(cc.check_closed_chain_dof(5))  # surface forgotten
    assert_wrong(cc.check_closed_chain_dof(2))  # object only
    assert_wrong(cc.check_closed_chain_dof(None))
    assert_wrong(cc.check_closed_chain_dof("four"))


def test_check_load_sharing():
    # by hand: robot 2 carries (1 - alpha) 146 N <= 40 N  <=>  alpha >= 0.72603
    for alpha in (0.7261, 0.8, 1.0):
        f_int = (1.0 - alpha) * 73.0 - alpha * 73.0
        assert_right(cc.check_load_sharing(alpha, f_int))
        F = np.array([0.0, 73.0, 0.0])
        assert internal_force(F, F, alpha)[1] == pytest.approx(f_int)
    assert_wrong(cc.check_load_sharing(0.7, (1 - 1.4) * 73.0))  # robot 2 still carries 43.8 N
    assert "43.80 N" in cc.check_load_sharing(0.7, (1 - 1.4) * 73.0).message
    assert_right(cc.check_load_sharing(0.726, (1 - 0.726) * 73.0 - 0.726 * 73.0))  # as printed
    assert_wrong(cc.check_load_sharing(0.274, (1 - 0.548) * 73.0))  # the shares swapped
    assert_wrong(cc.check_load_sharing(0.8, 0.0))  # f_int taken as independent of alpha
    assert_wrong(cc.check_load_sharing(0.8, 0.6 * 73.0))  # sign of f_int
    assert_wrong(cc.check_load_sharing(1.2, -1.4 * 73.0))
    assert_unanswered(cc.check_load_sharing(None, None))


def test_jq_condition_at_top():

    system = System()
    q, _ = manifold_state([0.0, 0.0], [0.0, 0.0], system.lengths, system.geom)
    sv = np.linalg.svd(transformation_jacobian(q, system.lengths, system.geom), compute_uv=False)
    right = sv[0] / sv[-1]
    assert 5.0 < right < 6.5  # pinned: 5.60 for the paper's scene
    assert_right(cc.check_jq_condition_at_top(right))
    assert_right(cc.check_jq_condition_at_top(5.60))
    assert_wrong(cc.check_jq_condition_at_top(right**2))
    assert_wrong(cc.check_jq_condition_at_top(1.0 / right))
    assert_wrong(cc.check_jq_condition_at_top(10.9))  # the worst point of the path, not the top
    assert_wrong(cc.check_jq_condition_at_top(None))


def test_jq_singular_x():
    assert_right(cc.check_jq_singular_x([-0.7, 0.7]))
    assert_right(cc.check_jq_singular_x((0.7, -0.695)))
    assert_right(cc.check_jq_singular_x({0.7, -0.7}))
    assert_right(cc.check_jq_singular_x([-0.71, 0.71]))  # at the 1 cm tolerance, round-off aside
    half = cc.check_jq_singular_x(0.7)  # one of two
    assert_wrong(half)
    assert "other" in half.message
    assert_wrong(cc.check_jq_singular_x([-0.7]))
    assert_wrong(cc.check_jq_singular_x([0.0, 0.7]))
    assert_wrong(cc.check_jq_singular_x([-0.5, 0.5]))
    assert_wrong(cc.check_jq_singular_x([-1.0, 1.0]))
    assert_wrong(cc.check_jq_singular_x("left"))
    assert_unanswered(cc.check_jq_singular_x(None))


@pytest.fixture(scope="module")
def ratio():

    b = inertia_bounds(paper_scenario())
    return b.kq_hi / b.kq_hi_paper


def test_property4_ratio(ratio):
    assert 2.0 < ratio < 3.0  # erratum 7 of the ledger: "more than twice"
    assert_right(cc.check_property4_ratio(ratio))
    assert_right(cc.check_property4_ratio(round(ratio, 2)))
    assert_wrong(cc.check_property4_ratio(1.0 / ratio))
    assert_wrong(cc.check_property4_ratio(1.0))
    assert_wrong(cc.check_property4_ratio(None))


def test_squeeze_design():
    # W = [0, 146, 0]: robot 2 carries (1 - alpha) 146 <= 40 and robot 1 alpha 146 <= 120,
    # so 0.726 <= alpha <= 0.822; f_int,x = 20 N squeezes (F_1x = +20, F_2x = -20)
    for alpha in (0.73, 0.78, 0.82):
        assert_right(cc.check_squeeze_design(alpha, 20.0))
    for alpha in (0.726, 0.822):  # the bounds as the solution prints them
        assert_right(cc.check_squeeze_design(alpha, 20.0))
    assert_wrong(cc.check_squeeze_design(0.72, 20.0))
    assert_wrong(cc.check_squeeze_design(0.78, -20.0))  # stretches
    assert_wrong(cc.check_squeeze_design(0.78, 10.0))  # half the squeeze
    assert_wrong(cc.check_squeeze_design(0.5, 20.0))  # robot 2 carries 73 N
    assert_wrong(cc.check_squeeze_design(0.9, 20.0))  # robot 1 carries 131 N
    assert_wrong(cc.check_squeeze_design(1.2, 20.0))
    assert_unanswered(cc.check_squeeze_design(None, None))
