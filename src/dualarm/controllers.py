"""The controllers the sampled loop can run, and the one call through which it runs them.

A scenario names its controller (:attr:`dualarm.Scenario.controller`, default ``"vsc"``, the law
(24) of Theorem 1 applied as (33)); the compiled loop of :mod:`dualarm.simulate` calls
:func:`controller_torque` at every sampling instant, which dispatches on the code of that name.
Every controller receives the same inputs: the measured state and force, the desired motion and
force, the kinematics at t_k, and one :class:`dualarm.vsc.ControllerData` record.

Adding a controller is one kernel with the signature of :func:`controller_torque` (less
``code``), one entry in :data:`CONTROLLERS` and one branch in :func:`controller_torque`.
"""

from __future__ import annotations

import numpy as np

from dualarm._jit import kernel
from dualarm.vsc import ControllerData, control_torque

__all__ = ["VSC", "CONTROLLERS", "controller_code", "controller_torque"]

#: Controller codes, as the compiled loop sees them.
VSC = 0

#: The valid values of :attr:`dualarm.Scenario.controller`, and their codes.
CONTROLLERS = {"vsc": VSC}


def controller_code(name) -> int:
    """The code of the controller called ``name``; ValueError listing the valid names if none."""
    if not isinstance(name, str):
        raise TypeError(f"controller must be a str, one of {sorted(CONTROLLERS)}, got {name!r}")
    if name not in CONTROLLERS:
        raise ValueError(f"controller must be one of {sorted(CONTROLLERS)}, got {name!r}")
    return CONTROLLERS[name]


@kernel
def controller_torque(
    q: np.ndarray,
    qd: np.ndarray,
    rp: np.ndarray,
    rp_dot: np.ndarray,
    f_meas: np.ndarray,
    int_ef: np.ndarray,
    rp_d: np.ndarray,
    rp_d_dot: np.ndarray,
    rp_d_ddot: np.ndarray,
    f_d: np.ndarray,
    lengths: np.ndarray,
    geom: np.ndarray,
    ctrl: ControllerData,
    kin: tuple,
):
    """The torque of the controller ``ctrl.code`` at a sampling instant.

    Parameters are those of :func:`dualarm.vsc.control_torque`; ``kin`` is the kinematics of
    the plant state at t_k.

    Returns
    -------
    tau : ndarray (6,)
        Joint torques [robot 1; robot 2], N m, held over the next control period.
    s : ndarray (6,)
        The switching function (22) at t_k (every controller reports it, for comparison).
    """
    # one branch per controller other than the VSC law, which is the last, default one
    return control_torque(
        q, qd, rp, rp_dot, f_meas, int_ef, rp_d, rp_d_dot, rp_d_ddot, f_d, lengths, geom, ctrl, kin
    )
