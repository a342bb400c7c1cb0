"""Tests of dualarm.sim.period: the control period on the reduced plant, run in slices; a run cut
into slices equals the uncut run bit for bit, and a batch slice equals the single runs."""

import dataclasses

import numpy as np

from dualarm import paper_scenario
from dualarm.sim import loop
from dualarm.sim.batch import stack_runs
from dualarm.sim.result import ROW_WIDTH, RUNNING
from dualarm.sim.scenario import desired_force
from dualarm.sim.slices import SliceRunner, slice_samples


def _runner(sc, t_final, per_slice):
    n = int(round(t_final / sc.Ts)) + 1
    out = np.full((n, ROW_WIDTH), np.nan)
    plant = loop.plant_data(sc)
    f_d0 = desired_force(0.0, plant.traj)
    return SliceRunner(loop.initial_plant_state(sc), f_d0, n, sc.Ts, plant,
                       loop.controller_data(sc), sc.force_limit, out, per_slice)  # fmt: skip


def test_a_sliced_run_equals_the_uncut_run_bit_for_bit():
    sc = paper_scenario()
    whole = _runner(sc, 0.3, 10_000)
    whole.run()
    cut = _runner(sc, 0.3, 7)
    slices = 0
    while cut.advance():
        slices += 1
    assert slices > 30 and whole.status == cut.status == 0
    assert whole.rows == cut.rows == 301
    assert np.array_equal(whole.out, cut.out)
    assert np.array_equal(whole.carry, cut.carry)


def test_a_batch_slice_equals_the_single_runs():
    base = paper_scenario()
    scs = [base, dataclasses.replace(base, gains=dataclasses.replace(base.gains, eps=3.0)),
           dataclasses.replace(base, initial_error=(0.02, 0.0))]  # fmt: skip
    singles = []
    for sc in scs:
        r = _runner(sc, 0.2, 50)
        r.run()
        singles.append(r.out)
    n = singles[0].shape[0]
    out = np.full((len(scs), n, ROW_WIDTH), np.nan)
    plant = stack_runs([loop.plant_data(sc) for sc in scs])
    ctrl = stack_runs([loop.controller_data(sc) for sc in scs])
    z0 = np.stack([loop.initial_plant_state(sc) for sc in scs])
    f_d0 = np.stack([desired_force(0.0, p) for p in plant.traj])
    batch = SliceRunner(z0, f_d0, n, base.Ts, plant, ctrl,
                        np.array([sc.force_limit for sc in scs]), out, 13)  # fmt: skip
    batch.run()
    assert np.all(batch.status == 0) and np.all(batch.rows == n)
    for b in range(len(scs)):
        assert np.array_equal(out[b], singles[b])


def test_slices_are_short_in_work():
    assert slice_samples(1e-3, 1) == 250
    assert slice_samples(1e-3, 100) == 40
    assert slice_samples(1e-3, 1, runs=64) == 62
    assert slice_samples(5.0, 1) == 1
    assert RUNNING < 0  # not a stop code
