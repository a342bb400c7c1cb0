"""Robot 2's pose and the desired force: the checks accept the worked answers and reject typical
wrong ones."""

import math
from math import asin, sqrt

from dualarm.teaching import problem_checks as pc
from tests.unit.teaching.helpers import assert_right, assert_wrong


def test_robot2_pose():
    y = sqrt(0.7**2 - 0.5**2)
    theta = -asin(-0.5 / 0.7)  # 0.7956 rad
    assert_right(pc.check_robot2_pose([1.5, y, -theta]))
    assert_right(pc.check_robot2_pose((1.5, 0.4899, -0.7956)))
    assert_wrong(pc.check_robot2_pose([-1.5, y, -theta]))  # forgot the mirror in x
    assert_wrong(pc.check_robot2_pose([1.5, y, theta]))  # forgot the mirror in theta
    assert "wrong sign" in pc.check_robot2_pose([1.5, y, theta]).message
    assert_right(pc.check_robot2_pose([1.5, y, round(-theta, 2)]))  # two decimals
    assert_right(pc.check_robot2_pose([1.5, y, 2 * math.pi - theta]))  # a whole turn on
    assert "degrees" in pc.check_robot2_pose([1.5, y, math.degrees(-theta)]).message
    assert "x_e2 and y_e2 are right" in pc.check_robot2_pose([1.5, y, 0.3]).message
    assert_wrong(pc.check_robot2_pose([-0.5, y, theta]))  # the world pose of the object
    assert_wrong(pc.check_robot2_pose(None))
    assert_wrong(pc.check_robot2_pose([1.5, y]))
    assert_wrong(pc.check_robot2_pose("1.5"))


def test_peak_contact_force():
    assert_right(pc.check_peak_contact_force(75, 1.0))
    assert_right(pc.check_peak_contact_force(-75, 1))  # the sign of the magnitude is forgiven
    assert_wrong(pc.check_peak_contact_force(25, 1.0))
    assert_wrong(pc.check_peak_contact_force(50, 1.0))
    assert_wrong(pc.check_peak_contact_force(75, 3.0))
    assert_wrong(pc.check_peak_contact_force(75, 5.0))  # a later peak, not the first
    # the hints point at the reasoning and do not give the answer away
    assert "75" not in pc.check_peak_contact_force(50, 1.0).message
    assert "t = 1 s" not in pc.check_peak_contact_force(75, 5.0).message
    assert_wrong(pc.check_peak_contact_force(None, None))
    assert_wrong(pc.check_peak_contact_force(75, None))
