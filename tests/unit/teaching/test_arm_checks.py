"""One arm, Property 1 and the box of (7): the checks accept the worked answers and reject typical
wrong ones."""

import numpy as np
import pytest

from dualarm.model.arm import arm_dynamics
from dualarm.model.params import ArmParams, Uncertainty
from dualarm.teaching import arm_checks as ac
from dualarm.teaching.arm_checks import arm_with_third_link_mass
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


def test_tool_arm_beta():
    # (35) by hand with m3 = 4 kg: 2+2+0.5 + 10(.25) + 10(.25) + 4(.01) + 10(1) + 4(1 + 1), ...
    right = [27.54, 9.04, 0.54, 19.0, 9.0, 0.4]
    assert_right(ac.check_tool_arm_beta(right))
    assert_right(ac.check_tool_arm_beta(np.array(right) * (1 + 5e-4)))
    assert_wrong(ac.check_tool_arm_beta([23.52, 7.02, 0.52, 17, 7, 0.2]))  # the unchanged arm
    # m3 L2^2 forgotten in beta_1
    assert_wrong(ac.check_tool_arm_beta([25.54, 9.04, 0.54, 19.0, 9.0, 0.4]))
    assert_wrong(ac.check_tool_arm_beta([27.54, 9.04, 0.54, 19.0, 9.0]))
    assert_right(ac.check_tool_arm_beta([27.5, 9.04, 0.54, 19.0, 9.0, 0.4]))  # three figures
    slips = {
        "l_ic3^2": [27.52, 9.04, 0.54, 19.0, 9.0, 0.4],
        "beta_i4": [27.54, 9.04, 0.54, 17.0, 9.0, 0.4],
        "I_i3 is unchanged": [28.04, 9.54, 1.04, 19.0, 9.0, 0.4],
    }
    for hint, answer in slips.items():
        res = ac.check_tool_arm_beta(answer)
        assert_wrong(res)
        assert hint in res.message, res.message
    assert_wrong(ac.check_tool_arm_beta(None))


def test_arm_inertia_bounds():
    # pinned values: eigenvalues of M_i at q_i2 = q_i3 = 0 for the tool arm (kg m^2)
    assert_right(ac.check_arm_inertia_bounds(0.4022, 55.33))
    assert_right(ac.check_arm_inertia_bounds(0.4040, 55.0))  # a coarse grid, within 1 %
    assert_wrong(ac.check_arm_inertia_bounds(55.33, 0.4022))  # swapped
    assert_wrong(ac.check_arm_inertia_bounds(0.4011, 44.17))  # the paper's arm
    assert_wrong(ac.check_arm_inertia_bounds(0.5, 55.33))
    assert_wrong(ac.check_arm_inertia_bounds(0.4022, None))


def test_arm_inertia_bounds_pinned_by_hand():
    """The extreme eigenvalues sit at the stretched arm; compute them from (34) directly."""

    M, _, _ = arm_dynamics(
        np.zeros(3), np.zeros(3), [27.54, 9.04, 0.54, 19.0, 9.0, 0.4], [1.0, 1.0, 0.2], 9.8
    )
    lam = np.linalg.eigvalsh(M)
    assert_right(ac.check_arm_inertia_bounds(lam[0], lam[-1]))


def test_edge_parameters():
    # |beta - beta_hat| = [9.52, 3.02, 0.22, 7, 3, 0.1] against delta = [10, 4, 0.3, 7, 3, 0.1]
    assert_right(ac.check_edge_parameters({4, 5, 6}))
    assert_right(ac.check_edge_parameters([6, 5, 4]))
    assert_wrong(ac.check_edge_parameters({3, 4, 5}))  # 0-based
    assert_wrong(ac.check_edge_parameters({1, 4, 5, 6}))
    assert_wrong(ac.check_edge_parameters({4, 5}))
    assert_wrong(ac.check_edge_parameters({7}))
    assert_wrong(ac.check_edge_parameters(None))
    assert_wrong(ac.check_edge_parameters(4))


def _inside_box(m3: float) -> bool:
    unc = Uncertainty()
    beta = np.asarray(arm_with_third_link_mass(m3).beta)
    return bool(np.all(np.abs(beta - unc.beta_hat_arm) <= np.asarray(unc.delta_beta_arm) + 1e-12))


def test_link3_mass_range_by_direct_evaluation():
    lo, hi = ac.link3_mass_range()
    assert lo == pytest.approx(0.0, abs=1e-9)
    assert hi == pytest.approx(ArmParams().links[2].m)  # by hand: beta_i4 = 15 + m_i3 <= 17
    for m in np.linspace(1e-3, hi, 7):
        assert _inside_box(m)
    assert not _inside_box(hi + 1e-3)


def test_check_link3_mass_range():
    assert_right(ac.check_link3_mass_range(0.0, 2.0))
    assert_wrong(ac.check_link3_mass_range(0.0, 2.0 + 0.48 / 2.01))  # only beta_i1's margin
    assert_wrong(ac.check_link3_mass_range(1.0, 2.0))
    assert "comes first" in ac.check_link3_mass_range(2.0, 0.0).message  # swapped
    assert_wrong(ac.check_link3_mass_range(0.0, 4.0))
    assert_wrong(ac.check_link3_mass_range("a", 2.0))
    assert_unanswered(ac.check_link3_mass_range(None, None))
