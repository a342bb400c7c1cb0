"""The sampled-data closed loop of Section IV: :func:`simulate` returns a
:class:`dualarm.sim.result.SimResult`.

How the loop is realised (the paper leaves it open; CONTRIBUTING.md, Conventions, and the ledger
chapter of the book give the reasons):

* Zero-order hold at the control period ``Ts``. At each sampling instant t_k the controller
  reads the state (q, q') and the force f(t_k-) measured by the sensor, i.e. the force the plant
  produced under the previous torque (at t = 0, f_d(0)), and computes tau_k by (33).
* Inside each interval the plant is integrated by ``substeps`` classical RK4 steps in the
  k = 2 independent coordinates r_p = (x, theta) and their rates: every stage rebuilds (q, q')
  on the constraint manifold by inverse kinematics, so ||Phi(q)|| stays at round-off by
  construction, and takes r_p'' and the force f from the constrained dynamics (12) projected on
  the manifold (:mod:`dualarm.model.manifold_plant`: a 2 x 2 reduced inertia instead of the
  10 x 10 KKT system of :func:`dualarm.model.plant.constrained_accelerations`, the same numbers
  to round-off).
* The integral of e_f = f - f_d in s_f (22) is integrated together with the plant (an analog
  integrator on the force signal), so it is exact up to the RK4 error.
* A run stops early, with ``success`` False and a message naming the time and the cause
  (:data:`dualarm.sim.result.STOP_REASONS`), when the state becomes non-finite, a force exceeds
  ``scenario.force_limit``, the object leaves the circle (|x| >= d3), an arm cannot reach its
  grasp, or J_q becomes singular.

The control period is one compiled kernel (``run_slice``), which runs a
slice of periods (about a quarter of a second of simulated time) and returns; :func:`simulate`
resumes it until t_final, so Python sees Ctrl-C between two slices, and :func:`run_in_slices`
hands a live view the run as it grows. Its data are named: the plant's inputs travel as one
:class:`PlantData`, the controller's as one :class:`dualarm.control.interface.ControllerData`
(with the measurement, the reference and the kinematics of the controller interface at each
t_k), and each output row follows :data:`dualarm.sim.result.ROW_LAYOUT`.
:func:`dualarm.sim.batch.simulate_batch` runs many scenarios through the same kernel.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from dualarm.base import validate as _validate
from dualarm.base.cold_start import compile_notice
from dualarm.control.controllers import controller_record
from dualarm.control.interface import ControllerData
from dualarm.model.params import GEOM_D3
from dualarm.sim.result import ROW_WIDTH, SimResult, result_from_rows, sample_count
from dualarm.sim.scenario import Scenario, desired_force_kernel, desired_motion_kernel
from dualarm.sim.slices import SliceRunner, slice_samples

__all__ = [
    "simulate",
    "run_in_slices",
    "start_run",
    "PlantData",
    "plant_data",
    "controller_data",
    "initial_plant_state",
]


class PlantData(NamedTuple):
    """The true plant and the task, as the compiled loop takes them (:func:`plant_data`).

    Attributes
    ----------
    substeps : int
        RK4 steps per control period.
    beta : ndarray (14,)
        True parameters [beta_0; beta_1; beta_2] (Property 6).
    lengths : ndarray (2, 3)
        Link lengths of robot 1 and robot 2, m.
    geom : ndarray (5,)
        [d1, d2, d3, alpha, g] (:attr:`dualarm.model.params.System.geom`, read by the ``GEOM_*``
        indices).
    elbow : ndarray (2,)
        Sign of q_i2 of each robot's inverse-kinematics branch.
    dist : ndarray (16,)
        The disturbances of Section IV (:attr:`dualarm.model.params.Disturbances.vector`, read
        by the ``DIST_*`` offsets).
    traj : ndarray (5,)
        The desired trajectory (38) (:attr:`dualarm.sim.scenario.DesiredTrajectory.vector`, read
        by the ``TRAJ_*`` indices).
    """

    substeps: int
    beta: np.ndarray
    lengths: np.ndarray
    geom: np.ndarray
    elbow: np.ndarray
    dist: np.ndarray
    traj: np.ndarray


def plant_data(scenario: Scenario) -> PlantData:
    """The :class:`PlantData` of a scenario: the true plant and the task."""
    _validate.instance(scenario, "scenario", Scenario)
    system = scenario.system
    return PlantData(
        substeps=int(scenario.substeps),
        beta=system.beta,
        lengths=np.ascontiguousarray(system.lengths, dtype=float),
        geom=system.geom,
        elbow=_validate.elbow_signs(scenario.elbow, "elbow", 2),
        dist=scenario.disturbances.vector,
        traj=scenario.trajectory.vector,
    )


def controller_data(scenario: Scenario) -> ControllerData:
    """The :class:`dualarm.control.interface.ControllerData` of a scenario: what its controller
    knows, by the rules of its law (:func:`dualarm.control.controllers.controller_record`)."""
    _validate.instance(scenario, "scenario", Scenario)
    return controller_record(
        scenario.controller,
        scenario.gains,
        scenario.hybrid,
        scenario.uncertainty,
        scenario.system,
    )


def initial_plant_state(scenario: Scenario) -> np.ndarray:
    """z(0) = [x(0), theta(0), 0, 0, 0, 0, 0, 0]: the object at rest at r_pd(0) + initial_error."""
    _validate.instance(scenario, "scenario", Scenario)
    traj = scenario.trajectory.vector
    rp_d, _, _ = desired_motion_kernel(0.0, traj, float(scenario.system.geom[GEOM_D3]))
    z0 = np.zeros(8)
    z0[0:2] = rp_d + np.asarray(scenario.initial_error, dtype=float)
    return z0


def start_run(scenario: Scenario, t_final: float) -> SliceRunner:
    """A run of ``scenario`` to ``t_final``, ready to advance slice by slice (a
    :class:`dualarm.sim.slices.SliceRunner` whose ``out`` holds the rows)."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a dualarm Scenario, got {type(scenario).__name__}")
    Ts = float(scenario.Ts)  # one compiled specialisation, whatever the type Ts was given in
    t_final, n = sample_count(t_final, Ts)
    out = np.empty((n, ROW_WIDTH))  # rows past the last one written are never returned
    plant = plant_data(scenario)
    f_d0 = desired_force_kernel(0.0, plant.traj)
    return SliceRunner(initial_plant_state(scenario), f_d0, n, Ts, plant,
                       controller_data(scenario), float(scenario.force_limit), out,
                       slice_samples(Ts, plant.substeps))  # fmt: skip


def run_in_slices(scenario: Scenario, t_final: float):
    """Simulate like :func:`simulate`, yielding the run so far after each slice (about
    :data:`dualarm.sim.slices.SLICE_TIME` of simulated time): a live view draws it as it grows.

    Yields
    ------
    SimResult
        The rows so far (views into the run's buffer, not copies); while the run goes on its
        ``status`` is :data:`dualarm.sim.result.RUNNING` and ``success`` False; the last one
        yielded is the finished run.
    """
    # checked at the call, not at the first next(): a generator would defer a bad argument
    _validate.instance(scenario, "scenario", Scenario)
    sample_count(t_final, float(scenario.Ts))
    return _slices(scenario, t_final)


def _slices(scenario: Scenario, t_final: float):
    with compile_notice("simulate", "the closed loop of Section IV"):  # its setup compiles too
        run = start_run(scenario, t_final)
        going = run.advance()
    while True:
        yield result_from_rows(run.out, int(run.rows), int(run.status), run.n, scenario,
                               copy=False)  # fmt: skip
        if not going:
            return
        going = run.advance()


def simulate(scenario: Scenario, t_final: float) -> SimResult:
    """Simulate the sampled-data VSC loop of Section IV from t = 0 to ``t_final``.

    The compiled loop runs in slices (:class:`dualarm.sim.slices.SliceRunner`) and returns to
    Python between them, so Ctrl-C stops a long run at once with a KeyboardInterrupt; a run cut
    into slices performs exactly the operations of an uncut one.

    Parameters
    ----------
    scenario : Scenario
        Plant, controller knowledge, gains, trajectories and the control period; see
        :func:`dualarm.paper_scenario`.
    t_final : float
        Final time, s, >= Ts. The result holds the samples t_k = k Ts, k = 0 .. round(t_final/Ts).

    Returns
    -------
    SimResult
        With ``success`` False and a message giving the time and the cause when the run diverged.
    """
    with compile_notice("simulate", "the closed loop of Section IV"):  # its setup compiles too
        run = start_run(scenario, t_final)
        run.advance()
    run.run()
    return result_from_rows(run.out, int(run.rows), int(run.status), run.n, scenario, copy=True)
