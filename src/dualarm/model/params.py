"""Physical parameters of the Section IV scenario as frozen dataclasses.

The model kernels never see these objects: each container turns into the plain arrays of the
internal API through a property (``.beta``, ``.Li``, ``.lengths``, ``.vector``, ``.geom``).
Defaults are the paper's values (Section IV); SI units throughout (kg, m, s, rad, N, N m).

Orderings (CONTRIBUTING.md, Conventions):

* ``beta`` (14,) = [m0, I0, beta_1 (6), beta_2 (6)] (Property 6),
* ``lengths`` (2, 3) = [[L11, L12, L13], [L21, L22, L23]],
* ``geom`` (5,) = [d1, d2, d3, alpha, g], read by name: ``geom[GEOM_ALPHA]`` (the ``GEOM_*``
  indices),
* ``dist`` (16,) = [arm amplitude (3), object amplitude (3), omega, phase 1 (3), phase 2 (3),
  phase 0 (3)] (:attr:`Disturbances.vector`), read by the ``DIST_*`` offsets.

The kernels index these vectors only through the named indices defined here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dualarm.base import validate as _validate

__all__ = [
    "Link",
    "ArmParams",
    "ObjectParams",
    "Geometry",
    "Disturbances",
    "Uncertainty",
    "System",
    "PAPER_LINKS",
    "arm_beta",
    "GEOM_D1",
    "GEOM_D2",
    "GEOM_D3",
    "GEOM_ALPHA",
    "GEOM_G",
    "DIST_ARM_AMPLITUDE",
    "DIST_OBJECT_AMPLITUDE",
    "DIST_OMEGA",
    "DIST_ARM1_PHASE",
    "DIST_ARM2_PHASE",
    "DIST_OBJECT_PHASE",
    "DIST_WIDTH",
    "geometry_vector",
    "BETA_NAMES",
    "AMPLITUDE_NAMES",
    "OutsideBound",
    "outside_bounds",
]

#: Index of d1 (robot 1's base at (-d1, 0), m) in geom (:attr:`Geometry.vector`).
GEOM_D1 = 0
#: Index of d2 (robot 2's base at (+d2, 0), m) in geom.
GEOM_D2 = 1
#: Index of d3 (the radius of the circle (37), m) in geom.
GEOM_D3 = 2
#: Index of alpha (the load-sharing weight of (10)-(13)) in geom.
GEOM_ALPHA = 3
#: Index of g (gravity along -Y, m/s^2) in geom.
GEOM_G = 4

#: First index of the arm amplitude (3,) in dist (:attr:`Disturbances.vector`).
DIST_ARM_AMPLITUDE = 0
#: First index of the object amplitude (3,) in dist.
DIST_OBJECT_AMPLITUDE = 3
#: Index of omega (rad/s) in dist.
DIST_OMEGA = 6
#: First index of robot 1's phases (3,) in dist.
DIST_ARM1_PHASE = 7
#: First index of robot 2's phases (3,) in dist.
DIST_ARM2_PHASE = 10
#: First index of the object's phases (3,) in dist.
DIST_OBJECT_PHASE = 13
#: Length of dist.
DIST_WIDTH = 16


def geometry_vector(value, name: str = "geom") -> np.ndarray:
    """geom = [d1, d2, d3, alpha, g] checked: finite, d3 > 0, 0 <= alpha <= 1."""
    geom = _validate.array(value, name, (5,))
    if not geom[GEOM_D3] > 0.0:
        raise ValueError(
            f"{name}[{GEOM_D3}] (d3, the circle radius) must be > 0, got {geom[GEOM_D3]}"
        )
    if not 0.0 <= geom[GEOM_ALPHA] <= 1.0:
        raise ValueError(f"{name}[{GEOM_ALPHA}] (alpha) must lie in [0, 1], got {geom[GEOM_ALPHA]}")
    return geom


def _tuple(value, name: str, n: int, *, nonnegative: bool = False) -> tuple[float, ...]:
    arr = _validate.array(value, name, (n,))
    if nonnegative and np.any(arr < 0.0):
        raise ValueError(f"{name} must be >= 0 elementwise, got {arr.tolist()}")
    return tuple(float(v) for v in arr)


@dataclass(frozen=True)
class Link:
    """One rigid link of a planar arm.

    Parameters
    ----------
    m : float
        Mass m_ij [kg], > 0.
    I : float
        Moment of inertia about the link's centre of mass I_ij [kg m^2], >= 0.
    lc : float
        Distance from the joint to the centre of mass l_cij [m], >= 0.
    L : float
        Link length L_ij [m], > 0.
    """

    m: float
    I: float  # noqa: E741  (the paper's symbol)
    lc: float
    L: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "m", _validate.real(self.m, "m", lo=0.0, lo_open=True))
        object.__setattr__(self, "I", _validate.real(self.I, "I", lo=0.0))
        object.__setattr__(self, "lc", _validate.real(self.lc, "lc", lo=0.0))
        object.__setattr__(self, "L", _validate.real(self.L, "L", lo=0.0, lo_open=True))


#: Section IV link data, identical for both robots:
#: m = (10, 10, 2) kg, I = (2, 2, 0.5) kg m^2, l_c = (0.5, 0.5, 0.1) m, L = (1, 1, 0.2) m.
PAPER_LINKS: tuple[Link, Link, Link] = (
    Link(m=10.0, I=2.0, lc=0.5, L=1.0),
    Link(m=10.0, I=2.0, lc=0.5, L=1.0),
    Link(m=2.0, I=0.5, lc=0.1, L=0.2),
)


def arm_beta(links: tuple[Link, Link, Link]) -> np.ndarray:
    """The base parameters beta_i (6,) of one arm from its link data, Eq. (35).

    beta_1 = I1 + I2 + I3 + m1 lc1^2 + m2 lc2^2 + m3 lc3^2 + m2 L1^2 + m3 (L1^2 + L2^2),
    beta_2 = I2 + I3 + m2 lc2^2 + m3 lc3^2 + m3 L2^2,   beta_3 = I3 + m3 lc3^2,
    beta_4 = m1 lc1 + (m2 + m3) L1,   beta_5 = m2 lc2 + m3 L2,   beta_6 = m3 lc3.
    Units: beta_1..3 [kg m^2], beta_4..6 [kg m].
    """
    _validate.instance(links, "links", (tuple, list))
    if len(links) != 3:
        raise ValueError(f"links must hold the 3 links of one arm, got {len(links)}")
    for link in links:
        _validate.instance(link, "links entry", Link)
    a, b, c = links
    return np.array(
        [
            a.I
            + b.I
            + c.I
            + a.m * a.lc**2
            + b.m * b.lc**2
            + c.m * c.lc**2
            + b.m * a.L**2
            + c.m * (a.L**2 + b.L**2),
            b.I + c.I + b.m * b.lc**2 + c.m * c.lc**2 + c.m * b.L**2,
            c.I + c.m * c.lc**2,
            a.m * a.lc + (b.m + c.m) * a.L,
            b.m * b.lc + c.m * b.L,
            c.m * c.lc,
        ]
    )


@dataclass(frozen=True)
class ArmParams:
    """One 3-link planar arm (Fig. 2): three :class:`Link` objects, base to tip.

    Attributes
    ----------
    beta : ndarray (6,)
        Eq. (35); with the paper's links [23.52, 7.02, 0.52, 17, 7, 0.2].
    Li : ndarray (3,)
        [L_i1, L_i2, L_i3] [m], this arm's link lengths (``lengths`` is always the (2, 3) array
        of both arms, :attr:`System.lengths`).
    """

    links: tuple[Link, Link, Link] = PAPER_LINKS

    def __post_init__(self) -> None:
        try:
            links = tuple(self.links)
        except TypeError:
            raise TypeError(
                f"links must be a tuple of three Link objects, got {self.links!r}"
            ) from None
        if len(links) != 3 or not all(isinstance(lk, Link) for lk in links):
            raise TypeError(f"links must be a tuple of three Link objects, got {self.links!r}")
        object.__setattr__(self, "links", links)

    @property
    def beta(self) -> np.ndarray:
        return arm_beta(self.links)

    @property
    def Li(self) -> np.ndarray:
        return np.array([lk.L for lk in self.links])


@dataclass(frozen=True)
class ObjectParams:
    """The grasped object (36): mass m0 [kg] > 0 and moment of inertia I0 [kg m^2] > 0.

    ``.beta`` is beta_0 = [m0, I0] (Section IV). Paper values m0 = 20 kg, I0 = 4 kg m^2.
    """

    m0: float = 20.0
    I0: float = 4.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "m0", _validate.real(self.m0, "m0", lo=0.0, lo_open=True))
        object.__setattr__(self, "I0", _validate.real(self.I0, "I0", lo=0.0, lo_open=True))

    @property
    def beta(self) -> np.ndarray:
        return np.array([self.m0, self.I0])


@dataclass(frozen=True)
class Geometry:
    """Bases, circle, load sharing and gravity (Section IV, Fig. 1).

    Parameters
    ----------
    d1 : float
        Robot 1's base sits at (-d1, 0) [m]. Paper: 1 m.
    d2 : float
        Robot 2's base sits at (+d2, 0), its x axis along -X [m]. Paper: 1 m.
    d3 : float
        Radius of the constraint circle sqrt(x^2 + y^2) = d3 (37) [m], > 0. Paper: 0.7 m.
    alpha : float
        Load-sharing weight of (10)-(13), 0 <= alpha <= 1. Paper: 0.5.
    g : float
        Gravity [m/s^2] along -Y. Paper: 9.8.

    ``.vector`` is geom = [d1, d2, d3, alpha, g] (indices ``GEOM_D1`` ... ``GEOM_G``).
    """

    d1: float = 1.0
    d2: float = 1.0
    d3: float = 0.7
    alpha: float = 0.5
    g: float = 9.8

    def __post_init__(self) -> None:
        object.__setattr__(self, "d1", _validate.real(self.d1, "d1"))
        object.__setattr__(self, "d2", _validate.real(self.d2, "d2"))
        object.__setattr__(self, "d3", _validate.real(self.d3, "d3", lo=0.0, lo_open=True))
        object.__setattr__(self, "alpha", _validate.real(self.alpha, "alpha", lo=0.0, hi=1.0))
        object.__setattr__(self, "g", _validate.real(self.g, "g"))

    @property
    def vector(self) -> np.ndarray:
        """geom (5,) for the kernels, laid out as the ``GEOM_*`` indices say."""
        geom = np.empty(5)
        geom[GEOM_D1], geom[GEOM_D2], geom[GEOM_D3] = self.d1, self.d2, self.d3
        geom[GEOM_ALPHA], geom[GEOM_G] = self.alpha, self.g
        return geom


@dataclass(frozen=True)
class Disturbances:
    """External disturbances f~_i(t) of (1) and f~_0(t) of (2), (36).

    Each is amplitude * sin(omega t + phase), elementwise: f~_i on robot i's three joints, a
    joint torque [N m] as in (1); f~_0 on the object, ordered [f_x, f_y, m_z] [N, N, N m].
    Paper: f~_i = [5, 5, 0.5] sin(0.5 pi t) for both robots, f~_0 = [10, 10, 0.5] sin(pi t / 2).
    The phases are not in the paper (zero by default); they let the reader decorrelate them.
    """

    arm_amplitude: tuple[float, float, float] = (5.0, 5.0, 0.5)
    object_amplitude: tuple[float, float, float] = (10.0, 10.0, 0.5)
    omega: float = math.pi / 2
    arm1_phase: tuple[float, float, float] = (0.0, 0.0, 0.0)
    arm2_phase: tuple[float, float, float] = (0.0, 0.0, 0.0)
    object_phase: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for name in (
            "arm_amplitude",
            "object_amplitude",
            "arm1_phase",
            "arm2_phase",
            "object_phase",
        ):
            object.__setattr__(self, name, _tuple(getattr(self, name), name, 3))
        object.__setattr__(self, "omega", _validate.real(self.omega, "omega"))

    def arm(self, i: int, t: float) -> np.ndarray:
        """f~_i(t) (3,) for robot i = 1 or 2, in its own base frame (1)."""
        if i not in (1, 2):
            raise ValueError(f"i must be 1 or 2, got {i!r}")
        phase = self.arm1_phase if i == 1 else self.arm2_phase
        return np.asarray(self.arm_amplitude) * np.sin(self.omega * t + np.asarray(phase))

    def object(self, t: float) -> np.ndarray:
        """f~_0(t) (3,) on the object, world frame (36)."""
        return np.asarray(self.object_amplitude) * np.sin(
            self.omega * t + np.asarray(self.object_phase)
        )

    @property
    def vector(self) -> np.ndarray:
        """dist (16,) for the kernels, laid out as the ``DIST_*`` offsets say."""
        dist = np.empty(DIST_WIDTH)
        dist[DIST_ARM_AMPLITUDE : DIST_ARM_AMPLITUDE + 3] = self.arm_amplitude
        dist[DIST_OBJECT_AMPLITUDE : DIST_OBJECT_AMPLITUDE + 3] = self.object_amplitude
        dist[DIST_OMEGA] = self.omega
        dist[DIST_ARM1_PHASE : DIST_ARM1_PHASE + 3] = self.arm1_phase
        dist[DIST_ARM2_PHASE : DIST_ARM2_PHASE + 3] = self.arm2_phase
        dist[DIST_OBJECT_PHASE : DIST_OBJECT_PHASE + 3] = self.object_phase
        return dist


@dataclass(frozen=True)
class Uncertainty:
    """The controller's estimates beta_hat and the error bounds of (7) (Section IV).

    Attributes (paper values): beta_hat_arm = [14, 4, 0.3, 10, 4, 0.1] (both robots),
    beta_hat_object = [10, 2], delta_beta_arm = [10, 4, 0.3, 7, 3, 0.1],
    delta_beta_object = [10, 2], delta_f_arm = [5, 5, 0.5], delta_f_object = [10, 10, 0.5].
    Units as for beta (35) and for the disturbances. ``.beta_hat`` and ``.delta_beta`` are the
    (14,) vectors in the ordering [object (2); robot 1 (6); robot 2 (6)].
    """

    beta_hat_arm: tuple[float, ...] = (14.0, 4.0, 0.3, 10.0, 4.0, 0.1)
    beta_hat_object: tuple[float, ...] = (10.0, 2.0)
    delta_beta_arm: tuple[float, ...] = (10.0, 4.0, 0.3, 7.0, 3.0, 0.1)
    delta_beta_object: tuple[float, ...] = (10.0, 2.0)
    delta_f_arm: tuple[float, ...] = (5.0, 5.0, 0.5)
    delta_f_object: tuple[float, ...] = (10.0, 10.0, 0.5)

    def __post_init__(self) -> None:
        object.__setattr__(self, "beta_hat_arm", _tuple(self.beta_hat_arm, "beta_hat_arm", 6))
        object.__setattr__(
            self, "beta_hat_object", _tuple(self.beta_hat_object, "beta_hat_object", 2)
        )
        for name, n in (
            ("delta_beta_arm", 6),
            ("delta_beta_object", 2),
            ("delta_f_arm", 3),
            ("delta_f_object", 3),
        ):
            object.__setattr__(self, name, _tuple(getattr(self, name), name, n, nonnegative=True))

    @property
    def beta_hat(self) -> np.ndarray:
        return np.concatenate([self.beta_hat_object, self.beta_hat_arm, self.beta_hat_arm])

    @property
    def delta_beta(self) -> np.ndarray:
        return np.concatenate([self.delta_beta_object, self.delta_beta_arm, self.delta_beta_arm])


@dataclass(frozen=True)
class System:
    """The whole plant: two arms, the object and the geometry.

    Attributes
    ----------
    beta : ndarray (14,)
        [m0, I0, beta_1, beta_2] (Property 6).
    lengths : ndarray (2, 3)
        Link lengths of robot 1 and robot 2.
    geom : ndarray (5,)
        [d1, d2, d3, alpha, g].
    """

    arm1: ArmParams = field(default_factory=ArmParams)
    arm2: ArmParams = field(default_factory=ArmParams)
    obj: ObjectParams = field(default_factory=ObjectParams)
    geometry: Geometry = field(default_factory=Geometry)

    def __post_init__(self) -> None:
        for name, kind in (
            ("arm1", ArmParams),
            ("arm2", ArmParams),
            ("obj", ObjectParams),
            ("geometry", Geometry),
        ):
            if not isinstance(getattr(self, name), kind):
                raise TypeError(f"{name} must be a {kind.__name__}, got {getattr(self, name)!r}")

    @property
    def beta(self) -> np.ndarray:
        return np.concatenate([self.obj.beta, self.arm1.beta, self.arm2.beta])

    @property
    def lengths(self) -> np.ndarray:
        return np.stack([self.arm1.Li, self.arm2.Li])

    @property
    def geom(self) -> np.ndarray:
        return self.geometry.vector


#: Names of the 14 entries of beta, [object (m0, I0); robot 1 (beta_1,1..6); robot 2 (beta_2,1..6)].
BETA_NAMES = ("m0", "I0") + tuple(f"beta_{i},{j}" for i in (1, 2) for j in range(1, 7))

#: Names of the disturbance amplitudes, in the order of :func:`outside_bounds`.
AMPLITUDE_NAMES = tuple(f"arm_amplitude[{k}]" for k in range(3)) + tuple(
    f"object_amplitude[{k}]" for k in range(3)
)


@dataclass(frozen=True)
class OutsideBound:
    """One parameter or disturbance amplitude of the true plant outside the controller's bound
    of (7): |value - estimate| > bound.

    Attributes
    ----------
    name : str
        An entry of :data:`BETA_NAMES` (a parameter, |beta - beta_hat| <= delta_beta), or
        ``"arm_amplitude[k]"``, ``"object_amplitude[k]"`` (a disturbance amplitude,
        |f~| <= delta f~; k = 0, 1, 2 for the x force, the y force and the moment).
    value : float
        The true value (units of beta (35), or N and N m).
    estimate : float
        beta_hat of the entry (0 for a disturbance).
    bound : float
        delta_beta or delta f~ of the entry.
    excess : float
        |value - estimate| - bound, > 0: by how much the box is left, same units.
    """

    name: str
    value: float
    estimate: float
    bound: float
    excess: float


def outside_bounds(
    system: System, uncertainty: Uncertainty, disturbances: Disturbances
) -> tuple[OutsideBound, ...]:
    """The entries of the true plant that lie outside the controller's bounds of (7): the
    parameters beta outside beta_hat +- delta_beta, and the disturbance amplitudes beyond
    delta f~ (the disturbances of Section IV are amplitude x sin, so |f~| <= |amplitude|).

    A value on the edge of its box is inside (up to 1e-9 of the bound, for the round-off of
    beta (35)): the paper's plant lies on the edge of its box in 8 of the 14 entries.
    Empty when the robustness assumption of Theorem 1 (A5 of the book) holds.
    """
    for name, value, kind in (
        ("system", system, System),
        ("uncertainty", uncertainty, Uncertainty),
        ("disturbances", disturbances, Disturbances),
    ):
        if not isinstance(value, kind):
            raise TypeError(f"{name} must be a {kind.__name__}, got {type(value).__name__}")
    values = np.concatenate(
        [
            system.beta,
            np.abs(disturbances.arm_amplitude),
            np.abs(disturbances.object_amplitude),
        ]
    )
    estimates = np.concatenate([uncertainty.beta_hat, np.zeros(6)])
    bounds = np.concatenate(
        [uncertainty.delta_beta, uncertainty.delta_f_arm, uncertainty.delta_f_object]
    )
    excess = np.abs(values - estimates) - bounds
    tol = 1e-9 * np.maximum(bounds, 1.0)
    return tuple(
        OutsideBound(
            name=name,
            value=float(values[k]),
            estimate=float(estimates[k]),
            bound=float(bounds[k]),
            excess=float(excess[k]),
        )
        for k, name in enumerate(BETA_NAMES + AMPLITUDE_NAMES)
        if excess[k] > tol[k]
    )
