"""Landing scenarios: YAML in ``msg_configs/scenarios/`` loaded into validated frozen dataclasses.

A scenario says where the landing starts (initial state), where and when it must end
(the along-track "set distance" x_target and the landing time T of the paper), the
segment boundaries (the paper's T_i, eq. 7), the ballast drop (by time or by altitude
crossing), the disturbances (mean wind, Dryden turbulence, 1-cosine gusts, seed), the
actuator limits (at most the vehicle's), the control rate and the touchdown limits.

Frames (as :mod:`airship_sim.dynamics`): earth x_E along the approach track from the
start of the landing, z_E down, altitude h = -z_E of the centre of volume (CV) above
the field; body axes FRD at the CV. Every number carries a unit (SI once loaded), read
by the machinery of :mod:`airship_sim.config`; every mistake is a
:class:`~airship_sim.errors.ConfigError` naming the file, the key path and what was
expected. ``python -m airship_sim.scenario FILE`` checks a file (exit 0 / 2).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .aerodynamics import profile_radius
from .config import (
    QuantitySpec,
    _read_quantity,
    build_dataclass,
    integer,
    load_yaml_file,
    quantity,
)
from .errors import ConfigError
from .gusts import W20_KT
from .vehicle import HullConfig, VehicleConfig, load_vehicle
from .wind import GustConfig, TurbulenceConfig, WindConfig

__all__ = [
    "ActuatorLimits",
    "BallastDropConfig",
    "GustSpec",
    "InitialState",
    "LandingTarget",
    "OpenLoopCommand",
    "Scenario",
    "TouchdownLimits",
    "WindSpec",
    "default_scenario_path",
    "hull_gust_stations",
    "load_scenario",
    "main",
    "scenario_dir",
]

_PI = math.pi
_TANKS = ("main_tank", "locker")
_TRIGGERS = ("time", "altitude")
_PENETRATION = ("point", "hull")


@dataclass(frozen=True)
class InitialState:
    """State at t = 0 (start of the landing), SI.

    altitude [m] of the CV above the field; airspeed [m/s] along the body x axis
    (air-relative, so the ground speed is airspeed - head wind); vertical_speed [m/s]
    positive up (earth); pitch [rad], pitch_rate [rad/s]; the actuator states: swivels
    [rad] and engine levers [1, fraction of T_max(V)]; static_heaviness [kg] of the
    loading at the start of the landing (W - B over g).
    """

    altitude: float = quantity("m", gt=0.0, le=3000.0)
    airspeed: float = quantity("m/s", ge=-5.0, le=40.0)
    vertical_speed: float = quantity("m/s", ge=-10.0, le=10.0)
    pitch: float = quantity("rad", ge=-_PI / 6, le=_PI / 6)
    pitch_rate: float = quantity("rad/s", ge=-0.5, le=0.5)
    side_swivel: float = quantity("rad", ge=-_PI, le=_PI)
    rear_swivel: float = quantity("rad", ge=-_PI, le=_PI)
    side_lever: float = quantity("1", ge=-1.0, le=1.0)
    rear_lever: float = quantity("1", ge=-1.0, le=1.0)
    static_heaviness: float = quantity("kg", ge=-1000.0, le=1000.0)


@dataclass(frozen=True)
class LandingTarget:
    """The terminal requirement (eq. 5): the CV over x_target [m] at time T [s];
    segment_boundaries [s] are the paper's t_i inside (0, T), increasing."""

    target_distance: float = quantity("m", gt=0.0, le=20000.0)
    landing_time: float = quantity("s", gt=0.0, le=7200.0)
    segment_boundaries: tuple[float, ...] = ()


@dataclass(frozen=True)
class BallastDropConfig:
    """A ballast drop (a segment boundary, eq. 7): ``mass`` [kg] of ``tank``, at
    ``time`` [s] (trigger "time") or when the CV descends through ``altitude`` [m]
    (trigger "altitude", located as an event on the Taylor series)."""

    trigger: str
    tank: str
    mass: float = quantity("kg", gt=0.0, le=5000.0)
    time: float = quantity("s", ge=0.0, default=0.0)
    altitude: float = quantity("m", gt=0.0, default=1.0)


@dataclass(frozen=True)
class GustSpec:
    """A 1-cosine gust (:class:`airship_sim.wind.GustConfig`) with units."""

    start: float = quantity("s", ge=0.0)
    ramp: float = quantity("s", gt=0.0, le=120.0)
    amplitude: float = quantity("m/s", ge=-30.0, le=30.0)
    axis: str = "w"
    shape: str = "full"


HULL_GUST_STATIONS = 48
"""Stations of the gust penetration along the hull (midpoints of equal lengths)."""


def hull_gust_stations(hull: HullConfig, n: int = HULL_GUST_STATIONS
                       ) -> tuple[tuple[float, float], ...]:
    """Stations of the frozen-turbulence gust penetration (:mod:`airship_sim.wind`):
    (distance [m] aft of the nose, weight) at the midpoints of n equal lengths of the
    hull, weighted by the cross-section area of the fitted profile (r^2, strip theory of
    the gust-acceleration terms), weights summing to 1."""
    a = 0.5 * hull.length
    xi = [a * (1.0 - (2 * j + 1) / n) for j in range(n)]  # arms forward of the CV
    area = [profile_radius(hull, x) ** 2 for x in xi]
    total = sum(area)
    return tuple((a - x, r2 / total) for x, r2 in zip(xi, area, strict=True))


@dataclass(frozen=True)
class WindSpec:
    """Disturbances: mean wind, Dryden turbulence (``turbulence``: none, light,
    moderate, severe: W20 = 0 / 15 / 30 / 45 kt), 1-cosine gusts, seed, and how the
    turbulence meets the hull (``gust_penetration``: ``point``, docs/physics.md's point model,
    or ``hull``, a frozen field carried past the hull, :mod:`airship_sim.wind`)."""

    direction: str
    turbulence: str
    mean_speed: float = quantity("m/s", ge=0.0, le=25.0)
    sample_interval: float = quantity("s", gt=0.0, le=10.0)
    min_airspeed: float = quantity("m/s", gt=0.0, le=5.0)
    seed: int = integer(ge=0, le=2**63 - 1)
    gusts: tuple[GustSpec, ...] = ()
    gust_penetration: str = "point"

    def to_wind_config(self, hull: HullConfig | None = None) -> WindConfig:
        """The :class:`~airship_sim.wind.WindConfig` of this section; ``hull`` gives the
        stations of ``gust_penetration: hull`` (:func:`hull_gust_stations`)."""
        stations: tuple[tuple[float, float], ...] = ()
        if self.gust_penetration == "hull":
            if hull is None:
                raise ValueError("gust_penetration 'hull' needs the vehicle's hull")
            stations = hull_gust_stations(hull)
        return WindConfig(
            mean_speed_mps=self.mean_speed, mean_direction=self.direction,
            turbulence=TurbulenceConfig(intensity=self.turbulence,
                                        sample_interval_s=self.sample_interval,
                                        min_airspeed_mps=self.min_airspeed,
                                        hull_stations=stations),
            gusts=tuple(GustConfig(start_s=g.start, ramp_s=g.ramp, amplitude_mps=g.amplitude,
                                   axis=g.axis, shape=g.shape) for g in self.gusts),
            seed=self.seed)


@dataclass(frozen=True)
class ActuatorLimits:
    """Limits the simulator enforces (at most the vehicle's): swivel ranges [rad],
    swivel rate [rad/s], lever range [1], elevator [rad]."""

    side_swivel_min: float = quantity("rad", ge=-_PI, le=_PI)
    side_swivel_max: float = quantity("rad", ge=-_PI, le=_PI)
    rear_swivel_min: float = quantity("rad", ge=-_PI, le=_PI)
    rear_swivel_max: float = quantity("rad", ge=-_PI, le=_PI)
    swivel_rate: float = quantity("rad/s", gt=0.0)
    lever_min: float = quantity("1", ge=-1.0, le=0.0)
    lever_max: float = quantity("1", gt=0.0, le=1.0)
    elevator: float = quantity("rad", gt=0.0)


@dataclass(frozen=True)
class TouchdownLimits:
    """What a good touchdown is: sink rate [m/s] of the lowest gear point, along-track
    error [m] of the CV from x_target, ground speed [m/s], |pitch| [rad]."""

    max_sink_rate: float = quantity("m/s", gt=0.0)
    max_along_track_error: float = quantity("m", gt=0.0)
    max_ground_speed: float = quantity("m/s", gt=0.0)
    max_pitch: float = quantity("rad", gt=0.0, le=_PI / 4)


@dataclass(frozen=True)
class OpenLoopCommand:
    """Fixed actuator commands of the paper's open-loop variants (elevator fixed),
    held from ``start`` [s] (0 for a single command; in a schedule, until the next
    entry's start)."""

    side_swivel: float = quantity("rad", ge=-_PI, le=_PI)
    side_lever: float = quantity("1", ge=-1.0, le=1.0)
    rear_swivel: float = quantity("rad", ge=-_PI, le=_PI)
    rear_lever: float = quantity("1", ge=-1.0, le=1.0)
    elevator: float = quantity("rad", ge=-_PI / 4, le=_PI / 4)
    start: float = quantity("s", ge=0.0, le=7200.0, default=0.0)


@dataclass(frozen=True)
class _ScenarioFile:
    name: str
    vehicle: str
    description: str
    initial: InitialState
    landing: LandingTarget
    wind: WindSpec
    actuator_limits: ActuatorLimits
    touchdown_limits: TouchdownLimits
    control_rate_hz: int = integer(ge=1, le=200)
    max_time: float = quantity("s", gt=0.0, le=7200.0)


@dataclass(frozen=True)
class Scenario:
    """A validated landing scenario (SI). Built by :func:`load_scenario`.

    ``ballast_drop`` and ``open_loop`` are None when the file has no such section.
    ``open_loop`` may be one command or a schedule (a YAML list, each entry with its
    ``start`` time, the first at 0, increasing: commands that change only at segment
    boundaries); ``open_loop_schedule`` holds all entries, ``open_loop`` the first.
    ``max_time`` [s] ends a simulation that has not touched down.
    """

    name: str
    description: str
    file: str
    vehicle: VehicleConfig
    initial: InitialState
    landing: LandingTarget
    wind: WindSpec
    actuator_limits: ActuatorLimits
    touchdown_limits: TouchdownLimits
    control_rate_hz: int
    max_time: float
    ballast_drop: BallastDropConfig | None = None
    open_loop: OpenLoopCommand | None = None
    open_loop_schedule: tuple[OpenLoopCommand, ...] = ()

    def open_loop_at(self, t: float) -> OpenLoopCommand | None:
        """The open-loop command held at time t [s] (None without an open_loop section)."""
        current = None
        for c in self.open_loop_schedule or ((self.open_loop,) if self.open_loop else ()):
            if c.start <= t + 1e-9:
                current = c
        return current

    @property
    def control_period(self) -> float:
        """Control tick [s] = 1 / control_rate_hz."""
        return 1.0 / self.control_rate_hz

    @property
    def wind_config(self) -> WindConfig:
        """The wind of :mod:`airship_sim.wind` for this scenario."""
        return self.wind.to_wind_config(self.vehicle.hull)


def scenario_dir() -> Path:
    """``msg_configs/scenarios/`` beside the package (source tree layout)."""
    return Path(__file__).resolve().parents[1] / "msg_configs" / "scenarios"


def default_scenario_path() -> Path:
    """The default landing: ``msg_configs/scenarios/default_landing.yaml``."""
    return scenario_dir() / "default_landing.yaml"


def _pop_section(data: dict[str, Any], key: str, file: str, path: str) -> Any:
    value = data.pop(key, None)
    if value is not None and not isinstance(value, (Mapping, list)):
        raise ConfigError(file, f"{path}.{key}" if path else key,
                          f"expected a mapping or a list, got {value!r}")
    return value


def _choice(value: str, choices: Sequence[str], file: str, key: str) -> None:
    if value not in choices:
        raise ConfigError(file, key, f"expected one of {', '.join(choices)}, got {value!r}")


def _read_boundaries(raw: Any, file: str, key: str) -> tuple[float, ...]:
    if raw is None:
        return ()
    if isinstance(raw, Mapping) and isinstance(raw.get("value"), list):
        spec = QuantitySpec("s", gt=0.0, length=len(raw["value"]))
        values = _read_quantity(raw, spec, file, key, False)
        assert isinstance(values, tuple)
        return values
    raise ConfigError(file, key, "expected {value: [t_1, t_2, ...], unit: s}")


def _read_gusts(raw: Any, file: str) -> tuple[GustSpec, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list):
        raise ConfigError(file, "wind.gusts", f"expected a list of gusts, got {raw!r}")
    gusts = []
    for i, g in enumerate(raw):
        key = f"wind.gusts[{i}]"
        spec = build_dataclass(GustSpec, g, file=file, path=key)
        _choice(spec.axis, ("u", "w"), file, f"{key}.axis")
        _choice(spec.shape, ("full", "ramp"), file, f"{key}.shape")
        gusts.append(spec)
    return tuple(gusts)


def _check(cond: bool, file: str, key: str, expected: str) -> None:
    if not cond:
        raise ConfigError(file, key, expected)


def _read_open_loop(raw: Any, file: str, max_time: float) -> tuple[OpenLoopCommand, ...]:
    """One command (a mapping) or a schedule (a list of commands with start times)."""
    if raw is None:
        return ()
    if isinstance(raw, Mapping):
        cmd = build_dataclass(OpenLoopCommand, raw, file=file, path="open_loop")
        _check(cmd.start == 0.0, file, "open_loop.start.value",
               f"expected 0 s for a single command, got {cmd.start:g} s")
        return (cmd,)
    _check(len(raw) > 0, file, "open_loop", "expected a command or a non-empty list of them")
    out: list[OpenLoopCommand] = []
    for i, entry in enumerate(raw):
        key = f"open_loop[{i}]"
        if not isinstance(entry, Mapping):
            raise ConfigError(file, key, f"expected a mapping (one command), got {entry!r}")
        cmd = build_dataclass(OpenLoopCommand, entry, file=file, path=key)
        if i == 0:
            _check(cmd.start == 0.0, file, f"{key}.start.value",
                   f"expected the first command to start at 0 s, got {cmd.start:g} s")
        else:
            _check(out[-1].start < cmd.start < max_time, file, f"{key}.start.value",
                   f"expected a start after {out[-1].start:g} s and before max_time "
                   f"{max_time:g} s, got {cmd.start:g} s")
        out.append(cmd)
    return tuple(out)


def load_scenario(path: str | Path | None = None, *,
                  vehicle: VehicleConfig | None = None) -> Scenario:
    """Load and check a scenario YAML (default :func:`default_scenario_path`).

    The vehicle file named by ``vehicle:`` (relative to ``msg_configs/``) is loaded
    too unless ``vehicle`` is given. Cross-field checks: segment boundaries increasing
    inside (0, T); drop time inside (0, max_time) or drop altitude below the start;
    dropped mass at most the tank's; actuator limits within the vehicle's; max_time at
    least T. Raises :class:`~airship_sim.errors.ConfigError`.
    """
    p = Path(path) if path is not None else default_scenario_path()
    file = str(p)
    data = dict(load_yaml_file(p))
    ballast_raw = _pop_section(data, "ballast_drop", file, "")
    open_raw = _pop_section(data, "open_loop", file, "")
    landing = data.get("landing")
    bounds_raw = None
    if isinstance(landing, Mapping):
        landing = dict(landing)
        bounds_raw = landing.pop("segment_boundaries", None)
        data["landing"] = landing
    wind = data.get("wind")
    gusts_raw = None
    if isinstance(wind, Mapping):
        wind = dict(wind)
        gusts_raw = wind.pop("gusts", None)
        data["wind"] = wind
    sf = build_dataclass(_ScenarioFile, data, file=file)
    _choice(sf.wind.direction, ("head", "tail"), file, "wind.direction")
    _choice(sf.wind.turbulence, tuple(W20_KT), file, "wind.turbulence")
    _choice(sf.wind.gust_penetration, _PENETRATION, file, "wind.gust_penetration")
    bounds = _read_boundaries(bounds_raw, file, "landing.segment_boundaries")
    T = sf.landing.landing_time
    for i, tb in enumerate(bounds):
        _check(0.0 < tb < T and (i == 0 or tb > bounds[i - 1]), file,
               f"landing.segment_boundaries.value[{i}]",
               f"expected increasing times inside (0, {T:g}) s, got {list(bounds)}")
    landing_t = LandingTarget(sf.landing.target_distance, T, bounds)
    wind_spec = WindSpec(sf.wind.direction, sf.wind.turbulence, sf.wind.mean_speed,
                         sf.wind.sample_interval, sf.wind.min_airspeed, sf.wind.seed,
                         _read_gusts(gusts_raw, file),
                         gust_penetration=sf.wind.gust_penetration)
    _check(sf.max_time >= T, file, "max_time.value",
           f"expected at least the landing time {T:g} s, got {sf.max_time:g} s")

    if vehicle is None:
        vpath = Path(sf.vehicle)
        if not vpath.is_absolute():
            vpath = p.resolve().parent.parent / vpath
        try:
            vehicle = load_vehicle(vpath)
        except ConfigError as exc:
            raise ConfigError(file, "vehicle", f"the vehicle file does not load: {exc}") from None
    pr, lim = vehicle.propulsion, sf.actuator_limits
    eps = 1e-12
    for which in ("side", "rear"):
        lo, hi = getattr(lim, f"{which}_swivel_min"), getattr(lim, f"{which}_swivel_max")
        vlo, vhi = getattr(pr, f"{which}_swivel_min"), getattr(pr, f"{which}_swivel_max")
        _check(vlo - eps <= lo < hi <= vhi + eps, file,
               f"actuator_limits.{which}_swivel_max",
               f"expected {which}_swivel_min < max within the vehicle's "
               f"[{math.degrees(vlo):g}, {math.degrees(vhi):g}] deg, got "
               f"[{math.degrees(lo):g}, {math.degrees(hi):g}] deg")
    _check(lim.swivel_rate <= pr.swivel_rate_limit + eps, file, "actuator_limits.swivel_rate",
           f"expected at most the vehicle's {math.degrees(pr.swivel_rate_limit):g} deg/s, got "
           f"{math.degrees(lim.swivel_rate):g} deg/s")
    _check(lim.lever_min >= pr.thrust_min_fraction - eps
           and lim.lever_max <= pr.thrust_max_fraction + eps, file, "actuator_limits.lever_min",
           f"expected levers within the vehicle's [{pr.thrust_min_fraction:g}, "
           f"{pr.thrust_max_fraction:g}], got [{lim.lever_min:g}, {lim.lever_max:g}]")
    _check(lim.elevator <= vehicle.fins.elevator_limit + eps, file, "actuator_limits.elevator",
           f"expected at most the vehicle's {math.degrees(vehicle.fins.elevator_limit):g} deg, "
           f"got {math.degrees(lim.elevator):g} deg")

    drop: BallastDropConfig | None = None
    if ballast_raw is not None:
        drop = build_dataclass(BallastDropConfig, ballast_raw, file=file, path="ballast_drop")
        _choice(drop.trigger, _TRIGGERS, file, "ballast_drop.trigger")
        _choice(drop.tank, _TANKS, file, "ballast_drop.tank")
        tank = getattr(vehicle.ballast, drop.tank)
        _check(drop.mass <= tank.mass, file, "ballast_drop.mass.value",
               f"expected at most the {drop.tank}'s {tank.mass:g} kg, got {drop.mass:g} kg")
        if drop.trigger == "time":
            _check(0.0 < drop.time < sf.max_time, file, "ballast_drop.time.value",
                   f"expected a time inside (0, {sf.max_time:g}) s, got {drop.time:g} s")
        else:
            _check(drop.altitude < sf.initial.altitude, file, "ballast_drop.altitude.value",
                   f"expected an altitude below the start ({sf.initial.altitude:g} m), got "
                   f"{drop.altitude:g} m")
    schedule = _read_open_loop(open_raw, file, sf.max_time)
    open_loop = schedule[0] if schedule else None
    return Scenario(name=sf.name, description=sf.description, file=file, vehicle=vehicle,
                    initial=sf.initial, landing=landing_t, wind=wind_spec,
                    actuator_limits=lim, touchdown_limits=sf.touchdown_limits,
                    control_rate_hz=sf.control_rate_hz, max_time=sf.max_time,
                    ballast_drop=drop, open_loop=open_loop, open_loop_schedule=schedule)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m airship_sim.scenario FILE...``: check scenario files; prints a
    summary of each, or the error (no traceback) and exits 2."""
    parser = argparse.ArgumentParser(prog="airship_sim.scenario",
                                     description="Check landing scenario YAML files.")
    parser.add_argument("files", nargs="*", type=Path, help="scenario files (default: the "
                        "default landing)")
    args = parser.parse_args(argv)
    for f in args.files or [default_scenario_path()]:
        try:
            sc = load_scenario(f)
        except ConfigError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        print(f"{f}: {sc.name}: from {sc.initial.altitude:g} m at {sc.initial.airspeed:g} m/s "
              f"to x = {sc.landing.target_distance:g} m in T = {sc.landing.landing_time:g} s")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
