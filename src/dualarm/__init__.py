"""dualarm: an executable companion to Yao, Gao, Chan and Cheng (1992),
"VSC coordinated control of two manipulator arms in the presence of environmental constraints"."""

__version__ = "0.1.0"

from .arm import arm_dynamics

__all__ = ["arm_dynamics", "__version__"]
