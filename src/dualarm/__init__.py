"""dualarm: an executable companion to Yao, Gao, Chan and Cheng (1992),
"VSC coordinated control of two manipulator arms in the presence of environmental constraints".

The public names used from outside (kept stable): :func:`arm_dynamics` (Eq. (34) for one arm),
:func:`paper_scenario`, :func:`simulate` and :class:`SimResult` (Section IV), and
:func:`dualarm.bounds.reaching_time_bound` (Eqs. (26)-(27)).
"""

__version__ = "0.1.0"

from dualarm.arm import arm_dynamics
from dualarm.bounds import ReachingBound, reaching_time_bound
from dualarm.scenario import DesiredTrajectory, Gains, Scenario, paper_scenario
from dualarm.simulate import SimResult, simulate, simulate_batch

__all__ = [
    "arm_dynamics",
    "paper_scenario",
    "Scenario",
    "Gains",
    "DesiredTrajectory",
    "simulate",
    "simulate_batch",
    "SimResult",
    "reaching_time_bound",
    "ReachingBound",
    "__version__",
]
