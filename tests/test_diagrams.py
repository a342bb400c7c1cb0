"""Tests of the Fig. 2 diagram (dualarm.views.diagrams)."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib import pyplot as plt  # noqa: E402

from dualarm.arm import forward_kinematics  # noqa: E402
from dualarm.params import ArmParams  # noqa: E402
from dualarm.views.diagrams import draw_arm, drawn_points  # noqa: E402


@pytest.mark.parametrize("i", [1, 2])
def test_drawn_tip_is_the_forward_kinematics(i):
    arm = ArmParams()
    q = np.array([2.03, -2.44, 0.93])
    tip = drawn_points(q, arm.Li, i)[3]
    x = forward_kinematics(q, arm.Li)
    assert tip[0] == pytest.approx(x[0] if i == 1 else -x[0])  # robot 2 is mirrored
    assert tip[1] == pytest.approx(x[1])


@pytest.mark.parametrize("i", [1, 2])
def test_draw_arm_labels_every_quantity(i):
    fig = draw_arm([1.35, -1.62, -0.26], i, title="t")
    texts = {t.get_text() for t in fig.axes[0].texts}
    for j in (1, 2, 3):
        assert f"$q_{{{i}{j}}}$" in texts
        assert f"$L_{{{i}{j}}}$" in texts
        assert f"$l_{{{i}c{j}}}$" in texts
    assert f"$x_{i}$" in texts and f"$\\theta_{{e{i}}}$" in texts
    ax = fig.axes[0]
    assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel()
    plt.close(fig)


def test_draw_arm_rejects_bad_input():
    with pytest.raises(ValueError):
        draw_arm([0.0, 1.0], 1)
    with pytest.raises(ValueError):
        draw_arm([0.0, 1.0, 0.0], 3)
