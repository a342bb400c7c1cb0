"""Tests of the Fig. 2 diagram (dualarm.views.diagrams)."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib import pyplot as plt  # noqa: E402

from dualarm.model.arm import forward_kinematics  # noqa: E402
from dualarm.model.params import ArmParams  # noqa: E402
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


def test_sampled_loop_draws_every_block_and_the_force_loop():
    from dualarm.views.diagrams import SAMPLED_LOOP_BLOCKS, draw_sampled_loop

    fig = draw_sampled_loop()
    ax = fig.axes[0]
    gids = {t.get_gid() for t in ax.texts}
    assert set(SAMPLED_LOOP_BLOCKS) <= gids
    for name in ("plant", "force_sensor", "zoh", "controller"):
        assert name in SAMPLED_LOOP_BLOCKS
    texts = " ".join(t.get_text() for t in ax.texts)
    assert "+Bf_m" in texts and "zero-order hold" in texts and "force sensor" in texts
    # the force loop: an arrow from the plant to the sensor and one from the sensor back
    arrows = [c for c in ax.get_children() if type(c).__name__ == "Annotation"]
    assert len(arrows) >= 6
    plt.close(fig)


def test_object_wrenches_satisfy_the_object_equation_2_and_the_internal_force_10():
    from dualarm.model.closed_chain import object_dynamics, surface_jacobian
    from dualarm.model.params import System
    from dualarm.views.diagrams import object_wrenches

    rng = np.random.default_rng(1)
    sysm = System()
    alpha = sysm.geometry.alpha
    M0, G0 = object_dynamics(sysm.beta[:2], sysm.geometry.g)
    for _ in range(20):
        phi = rng.uniform(0.3, np.pi - 0.3)
        p = np.array([0.7 * np.cos(phi), 0.7 * np.sin(phi), rng.normal()])
        f = rng.normal(size=4) * [10, 10, 1, 50]
        pdd, dist = rng.normal(size=3), rng.normal(size=3)
        w = object_wrenches(p, f, sysm, pdd=pdd, disturbance=dist)
        # (2): M0 pdd + C0 pd + G0 + f~0 = F1 + F2 - F_c, with C0 = 0
        assert np.allclose(M0 @ pdd + G0 + dist, w.F1 + w.F2 - w.Fc)
        assert np.allclose((1 - alpha) * w.F1 - alpha * w.F2, f[:3])  # (10)
        assert np.allclose(w.Fc, surface_jacobian(p) * f[3])
    with pytest.raises(ValueError, match="f must have shape"):
        object_wrenches(p, [1.0, 2.0])


def test_free_body_draws_the_four_forces_with_labels_and_units():
    from dualarm.views.diagrams import draw_free_body, object_wrenches

    w = object_wrenches([-0.5, 0.4899, 0.7956], [10.0, 0.0, 0.0, -50.0])
    fig = draw_free_body(w)
    ax = fig.axes[0]
    texts = {t.get_text() for t in ax.texts}
    assert {"$F_1$", "$F_2$", "$-G_0$ (weight)", "$-F_c$ (surface)"} <= texts
    assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel()
    arrows = [c for c in ax.get_children() if type(c).__name__ == "Annotation"]
    tips = sorted(tuple(np.round(a.xy, 6)) for a in arrows)
    expected = sorted(
        tuple(np.round(o + 0.004 * F[:2], 6))
        for o, F in zip(
            (w.p[:2] - [0.04, 0], w.p[:2] + [0.04, 0], w.p[:2], w.p[:2]),
            (w.F1, w.F2, w.weight, -w.Fc),
            strict=True,
        )
    )
    assert tips == expected  # each arrow is its force, to scale
    plt.close(fig)


def test_both_arms_are_drawn_at_the_desired_pose_of_their_time():
    from dualarm import paper_scenario
    from dualarm.model.plant import manifold_state
    from dualarm.sim.scenario import desired_motion
    from dualarm.views.diagrams import draw_both_arms

    sc = paper_scenario()
    fig = draw_both_arms(sc, 1.0)
    assert [ax.get_title() for ax in fig.axes] == [
        "Robot 1, in its own frame",
        "Robot 2, seen in the world frame",
    ]
    rp, _, _ = desired_motion(1.0, sc.trajectory.vector, sc.system.geometry.d3)
    q, _ = manifold_state(rp, np.zeros(2), sc.system.lengths, sc.system.geom)
    for i, ax in enumerate(fig.axes, start=1):
        arm = sc.system.arm1 if i == 1 else sc.system.arm2
        tip = drawn_points(q[3 * i - 3 : 3 * i], arm.Li, i)[3]
        drawn = np.vstack([line.get_xydata() for line in ax.get_lines()])
        assert np.min(np.linalg.norm(drawn - tip, axis=1)) < 1e-9  # the tip at time 1 s
        assert f"$q_{{{i}1}}$" in {t.get_text() for t in ax.texts}
    plt.close(fig)
    with pytest.raises(TypeError, match="scenario"):
        draw_both_arms("paper", 1.0)
    with pytest.raises(ValueError, match="t"):
        draw_both_arms(sc, -1.0)
