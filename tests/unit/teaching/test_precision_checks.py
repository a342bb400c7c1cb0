"""The precision of the boundary layer and the errors of a run: the checks accept the worked
answers and reject typical wrong ones."""

from math import log

import numpy as np
import pytest

from dualarm import paper_scenario, simulate
from dualarm.teaching import precision_checks as pr
from tests.unit.teaching.helpers import assert_right, assert_unanswered, assert_wrong


def test_box_precision():

    assert pr.check_box_precision(0.05 / 15 * 1e3, 50.0)
    assert not pr.check_box_precision(0.05 / 15, 50.0)  # metres
    assert not pr.check_box_precision(0.03 / 15 * 1e3, 50.0)  # Delta_theta
    assert not pr.check_box_precision(3.333, 30.0)
    assert pr.check_box_precision(3.3, 50.0)  # the chapter's two figures
    assert not pr.check_box_precision(3.6, 50.0)


def test_settling_time():

    assert pr.check_settling_time(0.05 + 4.6 / 15)  # the worked answer, 0.357 s
    assert pr.check_settling_time(0.357)
    assert not pr.check_settling_time(log(100) / 15)  # forgot t1
    assert not pr.check_settling_time(0.05 + log(10) / 15)  # 10 %
    assert not pr.check_settling_time(0.5)
    assert not pr.check_settling_time("later")
    assert not pr.check_settling_time(None).answered


def test_check_precision_design():
    assert_right(pr.check_precision_design(0.03, 20.0))
    assert_right(pr.check_precision_design(0.045, 30.0))
    assert_wrong(pr.check_precision_design(0.05, 15.0))  # the paper's: 3.33 mm
    assert_wrong(pr.check_precision_design(0.05, 50.0))  # K_p beyond the allowed 30 1/s
    assert_wrong(pr.check_precision_design(30.0, 20.0))  # Delta in mm/s
    assert_wrong(pr.check_precision_design(0.046, 30.0))
    assert_wrong(pr.check_precision_design(-0.01, 20.0))
    assert_unanswered(pr.check_precision_design(None, None))


def test_contact_force_error():

    r = simulate(paper_scenario(), 2.0)
    late = r.t >= 1.0
    assert pr.check_contact_force_error(np.abs(r.e_f[late, 3]).max(), r)
    assert not pr.check_contact_force_error(np.abs(r.e_f[:, 3]).max(), r)
    assert not pr.check_contact_force_error(np.abs(r.e_f[late, 0]).max(), r)
    right = np.abs(r.e_f[late, 3]).max()
    assert pr.check_contact_force_error(float(f"{right:.2g}"), r)  # two figures
    assert "absolute value" in pr.check_contact_force_error(-right, r).message
    assert "mN" in pr.check_contact_force_error(right * 1e3, r).message
    # the share of the run's own smallest |f_nd| (f_nd = -50 - 25 sin(pi t / 2): 50 N on [0, 2] s)
    assert np.abs(r.f_des[:, 3]).min() == pytest.approx(50.0)
    assert f"{right / 50:.1%}" in pr.check_contact_force_error(right, r).message
