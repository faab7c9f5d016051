"""Vehicle data (the YAML of msg_configs/) and mass properties of the airship.

Frames: body axes x forward, z down (FRD), origin at the centre of volume (CV),
which is also the centre of buoyancy and stays fixed when ballast drops. Every
quantity is SI (m, kg, kg m^2, rad, N, s) once loaded.

* :func:`load_vehicle` reads ``msg_configs/zeppelin_nt.yaml`` into the frozen
  :class:`VehicleConfig` (every number checked for unit and range).
* :class:`MassProperties` holds mass, CG and pitch inertia about the CV for one
  segment; :func:`ballast_drop` gives the properties after a drop (the paper's
  eq. 7 as a segment boundary; docs/physics.md "Ballast drop").
* :func:`added_masses` and :func:`mass_matrix` give Lamb's added masses and the
  3x3 mass matrix of docs/physics.md, inverted once per segment in Python.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .atmosphere import isa_density
from .config import Table, build_dataclass, integer, load_yaml_file, quantity, table
from .errors import ConfigError

__all__ = [
    "AddedMasses",
    "BallastConfig",
    "BallastTank",
    "FinConfig",
    "HullConfig",
    "LandingGearConfig",
    "MassConfig",
    "MassProperties",
    "NumericsConfig",
    "PropulsionConfig",
    "VehicleConfig",
    "added_masses",
    "ballast_drop",
    "default_vehicle_path",
    "drop_tank",
    "load_vehicle",
    "mass_matrix",
    "with_mass",
]

_PI = math.pi


# --- the vehicle file, section by section ----------------------------------------------


@dataclass(frozen=True)
class HullConfig:
    """Envelope geometry and hull aerodynamics (Jones & DeLaurier, docs/physics.md)."""

    length: float = quantity("m", gt=0.0)
    max_diameter: float = quantity("m", gt=0.0)
    span_with_fins: float = quantity("m", gt=0.0)
    envelope_volume: float = quantity("m^3", gt=0.0)
    cb_from_nose: float = quantity("m", gt=0.0)
    profile_exponent: float = quantity("1", gt=1.0, le=10.0)
    lamb_k1: float = quantity("1", ge=0.0, le=1.0)
    lamb_k2: float = quantity("1", ge=0.0, le=1.0)
    lamb_k_pitch: float = quantity("1", ge=0.0, le=1.0)
    potential_i1: float = quantity("m^2", ge=0.0)
    potential_i3: float = quantity("m^3", ge=0.0)
    volume_second_moment: float = quantity("m^5", gt=0.0)
    axial_drag_coefficient: float = quantity("1", ge=0.0, le=1.0)
    crossflow_drag_coefficient: float = quantity("1", ge=0.0, le=2.0)
    crossflow_gauss_points: int = integer(ge=1, le=24)


@dataclass(frozen=True)
class MassConfig:
    """Loading of the reference state: total mass (gas and ballonet air included)."""

    total_mass: float = quantity("kg", gt=0.0)
    static_heaviness: float = quantity("kg", ge=-2000.0, le=2000.0)
    cg: tuple[float, ...] = quantity("m", ge=-20.0, le=20.0, length=2)
    pitch_inertia_cg: float = quantity("kg m^2", gt=0.0)


@dataclass(frozen=True)
class FinConfig:
    """Tail fins and elevator, at ``arm`` aft of the CV."""

    lift_slope_area: float = quantity("m^2/rad", ge=0.0)
    crossflow_drag_area: float = quantity("m^2", ge=0.0)
    arm: float = quantity("m", gt=0.0)
    elevator_effectiveness: float = quantity("m^2/rad", ge=0.0)
    elevator_limit: float = quantity("rad", gt=0.0, le=math.radians(45.0))


@dataclass(frozen=True)
class PropulsionConfig:
    """Side engine pair (swivelling), rear engine, thrust table and actuator limits."""

    side_engines: int = integer(ge=1, le=4)
    side_position: tuple[float, ...] = quantity("m", ge=-60.0, le=60.0, length=2)
    rear_position: tuple[float, ...] = quantity("m", ge=-60.0, le=60.0, length=2)
    engine_power: float = quantity("W", gt=0.0)
    propeller_diameter: float = quantity("m", gt=0.0)
    max_thrust_per_engine: Table = table("m/s", "N", x_ge=0.0, y_gt=0.0)  # noqa: RUF009
    thrust_fit_degree: int = integer(ge=0, le=4)
    thrust_min_fraction: float = quantity("1", ge=-1.0, le=0.0)
    thrust_max_fraction: float = quantity("1", gt=0.0, le=1.0)
    engine_time_constant: float = quantity("s", gt=0.0, le=30.0)
    side_swivel_min: float = quantity("rad", ge=-_PI, le=_PI)
    side_swivel_max: float = quantity("rad", ge=-_PI, le=_PI)
    rear_swivel_min: float = quantity("rad", ge=-_PI, le=_PI)
    rear_swivel_max: float = quantity("rad", ge=-_PI, le=_PI)
    swivel_rate_limit: float = quantity("rad/s", gt=0.0, le=math.radians(90.0))
    swivel_time_constant: float = quantity("s", gt=0.0, le=10.0)


@dataclass(frozen=True)
class BallastTank:
    """A droppable water ballast: mass and station [x, z] (body, from the CV)."""

    mass: float = quantity("kg", ge=0.0, le=5000.0)
    position: tuple[float, ...] = quantity("m", ge=-60.0, le=60.0, length=2)


@dataclass(frozen=True)
class BallastConfig:
    """The droppable ballast of the vehicle."""

    main_tank: BallastTank
    locker: BallastTank


@dataclass(frozen=True)
class LandingGearConfig:
    """Touchdown points [x, z] in body axes from the CV (z down: positive below)."""

    car_gear: tuple[float, ...] = quantity("m", ge=-60.0, le=60.0, length=2)
    rear_gear: tuple[float, ...] = quantity("m", ge=-60.0, le=60.0, length=2)

    @property
    def points(self) -> tuple[tuple[float, float], ...]:
        """All gear points as (x, z) pairs, in a fixed order (car, rear)."""
        return ((self.car_gear[0], self.car_gear[1]), (self.rear_gear[0], self.rear_gear[1]))


@dataclass(frozen=True)
class NumericsConfig:
    """Model choices that keep the right-hand side analytic."""

    airspeed_regularisation: float = quantity("m/s", gt=0.0, le=1.0)


@dataclass(frozen=True)
class VehicleConfig:
    """The whole vehicle file, in SI. Built by :func:`load_vehicle`."""

    name: str
    hull: HullConfig
    mass: MassConfig
    fins: FinConfig
    propulsion: PropulsionConfig
    ballast: BallastConfig
    landing_gear: LandingGearConfig
    numerics: NumericsConfig


def default_vehicle_path() -> Path:
    """``msg_configs/zeppelin_nt.yaml`` beside the package (source tree layout)."""
    return Path(__file__).resolve().parents[1] / "msg_configs" / "zeppelin_nt.yaml"


def load_vehicle(path: str | Path | None = None) -> VehicleConfig:
    """Load and check the vehicle YAML (default :func:`default_vehicle_path`).

    Every number must carry a unit of the right dimension and a source. Besides
    the per-field ranges, cross-field checks: swivel min < max, thrust table
    long enough for its fit, CG inside the hull. Raises ConfigError.
    """
    p = Path(path) if path is not None else default_vehicle_path()
    file = str(p)
    cfg = build_dataclass(VehicleConfig, load_yaml_file(p), file=file, require_source=True)
    pr = cfg.propulsion
    for which in ("side", "rear"):
        lo = getattr(pr, f"{which}_swivel_min")
        hi = getattr(pr, f"{which}_swivel_max")
        if not lo < hi:
            raise ConfigError(file, f"propulsion.{which}_swivel_max",
                              f"expected a value above {which}_swivel_min "
                              f"({math.degrees(lo):g} deg), got {math.degrees(hi):g} deg")
    if len(pr.max_thrust_per_engine.x) <= pr.thrust_fit_degree:
        raise ConfigError(file, "propulsion.thrust_fit_degree",
                          f"expected a degree below the number of table points "
                          f"({len(pr.max_thrust_per_engine.x)}), got {pr.thrust_fit_degree}")
    half_diameter = 0.5 * cfg.hull.max_diameter
    if abs(cfg.mass.cg[0]) > 0.5 * cfg.hull.length or abs(cfg.mass.cg[1]) > half_diameter + 5:
        raise ConfigError(file, "mass.cg.value", "expected a CG inside the hull and car, got "
                          f"{list(cfg.mass.cg)} m")
    return cfg


# --- mass properties, added masses, mass matrix ------------------------------------------


@dataclass(frozen=True)
class MassProperties:
    """Mass properties of one segment (constant between ballast drops).

    mass [kg] total (structure, gas, ballonet air, ballast); cg_x, cg_z [m] CG in
    body axes from the CV; inertia_cv [kg m^2] pitch inertia about the CV
    (I_O = I_yG + m (x_G^2 + z_G^2)); static_heaviness [kg] = (W - B)/g, held
    constant below pressure height by the ballonets (docs/physics.md).
    """

    mass: float
    cg_x: float
    cg_z: float
    inertia_cv: float
    static_heaviness: float

    @classmethod
    def from_config(cls, cfg: VehicleConfig) -> MassProperties:
        m = cfg.mass.total_mass
        xg, zg = cfg.mass.cg
        return cls(mass=m, cg_x=xg, cg_z=zg,
                   inertia_cv=cfg.mass.pitch_inertia_cg + m * (xg * xg + zg * zg),
                   static_heaviness=cfg.mass.static_heaviness)

    @property
    def inertia_cg(self) -> float:
        """Pitch inertia about the CG, I_yG = I_O - m (x_G^2 + z_G^2) [kg m^2]."""
        return self.inertia_cv - self.mass * (self.cg_x ** 2 + self.cg_z ** 2)

    def with_heaviness(self, static_heaviness: float) -> MassProperties:
        """The same ship loaded to another static heaviness [kg]: mass changes by the
        difference, as if ballast were added at the CG (CG and I_yG kept)."""
        dm = static_heaviness - self.static_heaviness
        m = self.mass + dm
        return MassProperties(mass=m, cg_x=self.cg_x, cg_z=self.cg_z,
                              inertia_cv=self.inertia_cg + m * (self.cg_x ** 2 + self.cg_z ** 2),
                              static_heaviness=static_heaviness)


def ballast_drop(props: MassProperties, dropped_mass: float, x_b: float,
                 z_b: float) -> MassProperties:
    """Mass properties after dropping ``dropped_mass`` [kg] from station (x_b, z_b) [m].

    The paper's eq. 7 (segment conjugation) with docs/physics.md "Ballast drop":
    m' = m - dm, x_G' = (m x_G - dm x_b)/m', z_G' = (m z_G - dm z_b)/m',
    I_O' = I_O - dm (x_b^2 + z_b^2) about the fixed CV, heaviness' = heaviness - dm.
    Velocities stay continuous (the water leaves at the ship's velocity), so the
    state vector carries over unchanged; only the parameters change.
    """
    if not 0.0 < dropped_mass < props.mass:
        raise ValueError(f"dropped mass must be in (0, {props.mass:g}) kg, got {dropped_mass!r}")
    m = props.mass - dropped_mass
    return MassProperties(
        mass=m,
        cg_x=(props.mass * props.cg_x - dropped_mass * x_b) / m,
        cg_z=(props.mass * props.cg_z - dropped_mass * z_b) / m,
        inertia_cv=props.inertia_cv - dropped_mass * (x_b * x_b + z_b * z_b),
        static_heaviness=props.static_heaviness - dropped_mass,
    )


def drop_tank(props: MassProperties, tank: BallastTank, fraction: float = 1.0) -> MassProperties:
    """:func:`ballast_drop` of ``fraction`` of a configured tank."""
    return ballast_drop(props, fraction * tank.mass, tank.position[0], tank.position[1])


@dataclass(frozen=True)
class AddedMasses:
    """Lamb's added masses [kg, kg, kg m^2] and the displaced air mass rho V [kg]."""

    a11: float
    a33: float
    a55: float
    displaced_mass: float


def added_masses(hull: HullConfig, density: float | None = None) -> AddedMasses:
    """A11 = k1 rho V, A33 = k2 rho V, A55 = k' rho I_V (docs/physics.md, Lamb's factors).

    ``density`` [kg/m^3] defaults to ISA sea level; per segment use the density at
    the segment's start altitude (the added masses are segment constants).
    """
    rho = isa_density(0.0) if density is None else density
    rv = rho * hull.envelope_volume
    return AddedMasses(a11=hull.lamb_k1 * rv, a33=hull.lamb_k2 * rv,
                       a55=hull.lamb_k_pitch * rho * hull.volume_second_moment,
                       displaced_mass=rv)


def mass_matrix(props: MassProperties, added: AddedMasses) -> np.ndarray:
    """The 3x3 mass matrix of docs/physics.md acting on [du, dw, dq] (body FRD, about the CV).

    M = [[m + A11, 0, m z_G], [0, m + A33, -m x_G], [m z_G, -m x_G, I_O + A55]].
    """
    m = props.mass
    return np.array([
        [m + added.a11, 0.0, m * props.cg_z],
        [0.0, m + added.a33, -m * props.cg_x],
        [m * props.cg_z, -m * props.cg_x, props.inertia_cv + added.a55],
    ])


def with_mass(cfg: VehicleConfig, props: MassProperties) -> VehicleConfig:
    """The vehicle config with its mass section replaced by ``props``."""
    return replace(cfg, mass=MassConfig(total_mass=props.mass,
                                        static_heaviness=props.static_heaviness,
                                        cg=(props.cg_x, props.cg_z),
                                        pitch_inertia_cg=props.inertia_cg))
