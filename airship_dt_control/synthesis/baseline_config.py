"""Settings of the baseline controller (:mod:`.baseline`): the reference path, the
outer loops, the pitch loop and the allocation, one frozen dataclass each, loaded from
``msg_configs/baseline.yaml`` (an unknown or missing key, a wrong unit or an out-of-range
value is a ConfigError naming the file and the key)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from airship_sim.config import load_dataclass, quantity

_PI = math.pi

__all__ = [
    "AllocationConfig",
    "AxisLoopConfig",
    "BaselineConfig",
    "PitchLoopConfig",
    "ReferenceConfig",
    "VerticalLoopConfig",
    "default_baseline_config_path",
    "load_baseline_config",
]


@dataclass(frozen=True)
class ReferenceConfig:
    """Reference path: hover_lead_time [s] (the along-track reference is at rest over the
    target this long before the final descent); hover_clearance [m] of the lowest gear point
    when the final descent starts; final_descent_rate [m/s] (> 0, down); pitch [rad] set;
    path_pitch_gain [1] times the reference flight-path angle through the air is added to
    it (nose down on the descent keeps the angle of attack, and so the hull's Munk moment
    and lift, small), faded out below the ground speed path_pitch_speed [m/s], at most
    max_path_pitch [rad]; braking_force [N]: the along-track reference asks at most this
    braking force beyond the hull drag at the reference speed (in the mean wind), else it
    is stretched in time (:meth:`ReferencePath.plan`)."""

    hover_lead_time: float = quantity("s", ge=0.0, le=600.0)
    hover_clearance: float = quantity("m", gt=0.0, le=100.0)
    final_descent_rate: float = quantity("m/s", gt=0.0, le=2.0)
    pitch: float = quantity("rad", ge=-_PI / 18, le=_PI / 18)
    path_pitch_gain: float = quantity("1", ge=0.0, le=2.0)
    path_pitch_speed: float = quantity("m/s", gt=0.0, le=30.0)
    max_path_pitch: float = quantity("rad", ge=0.0, le=_PI / 9)
    braking_force: float = quantity("N", ge=0.0, le=1e4)


@dataclass(frozen=True)
class AxisLoopConfig:
    """One translational loop: natural_frequency [rad/s], damping [1], integral_time [s]
    (0: none), integral_limit [m/s] (clamp of the integral's velocity share),
    max_speed_correction [m/s] (clamp of the position loop's velocity correction);
    max_force [N]: the largest engine force the loop asks for (along track: +-; vertical:
    up, with :attr:`VerticalLoopConfig.min_force` [N] the most downward)."""

    natural_frequency: float = quantity("rad/s", gt=0.0, le=5.0)
    damping: float = quantity("1", gt=0.0, le=5.0)
    integral_time: float = quantity("s", ge=0.0, le=1000.0)
    integral_limit: float = quantity("m/s", ge=0.0, le=10.0)
    max_speed_correction: float = quantity("m/s", gt=0.0, le=20.0)
    max_force: float = quantity("N", gt=0.0, le=1e5)

    @property
    def velocity_gain(self) -> float:
        """k_v = 2 zeta omega [1/s]."""
        return 2.0 * self.damping * self.natural_frequency

    @property
    def position_gain(self) -> float:
        """k_p = omega / (2 zeta) [1/s]."""
        return self.natural_frequency / (2.0 * self.damping)


@dataclass(frozen=True)
class VerticalLoopConfig(AxisLoopConfig):
    """The vertical loop (:class:`AxisLoopConfig`) plus flare_rate [1/s, given in rad/s]:
    the sink is limited to final_descent_rate + flare_rate * (lowest gear height)."""

    flare_rate: float = quantity("rad/s", gt=0.0, le=5.0)
    min_force: float = quantity("N", ge=-1e5, le=0.0)


@dataclass(frozen=True)
class PitchLoopConfig:
    """Pitch loop: natural_frequency [rad/s], damping [1], integral_time [s] (0: none),
    integral_limit [rad] (clamp of the integral as a pitch error)."""

    natural_frequency: float = quantity("rad/s", gt=0.0, le=5.0)
    damping: float = quantity("1", gt=0.0, le=5.0)
    integral_time: float = quantity("s", ge=0.0, le=1000.0)
    integral_limit: float = quantity("rad", ge=0.0, le=_PI / 6)


@dataclass(frozen=True)
class AllocationConfig:
    """Allocation: rear_swivel [rad] held; min_rear_lever_arm [m]; min_side_force [N]: the
    side pair's thrust vector changes between forward and reversed thrust (whichever the
    swivel range reaches better, with branch_hysteresis [rad]) only for a wanted force
    above this;
    margins [1] on the swivel rate, lever and elevator ranges; swivel_range_margin [rad]
    kept from both ends of the swivel ranges; force_weight_horizontal [1]
    (weight of along-track force error against vertical when the vector cannot give both);
    air_data_time_constant [s] of the wind low-pass (0: raw); gust_feedforward [1]: share
    of the force (rho V + A11, A33) a_g with which the air's acceleration a_g carries the
    ship that the engines cancel (from the low-passed rate of the measured wind);
    swivel_filter_time_constant [s]: the swivel target follows the side pair's wanted
    force low-passed with it (0: raw), the lever takes the fast part."""

    rear_swivel: float = quantity("rad", ge=0.0, le=_PI)
    min_rear_lever_arm: float = quantity("m", gt=0.0, le=100.0)
    min_side_force: float = quantity("N", ge=0.0, le=1e4)
    branch_hysteresis: float = quantity("rad", ge=0.0, le=_PI / 2)
    swivel_rate_margin: float = quantity("1", gt=0.0, le=1.0)
    swivel_range_margin: float = quantity("rad", ge=0.0, le=_PI / 18)
    lever_margin: float = quantity("1", gt=0.0, le=1.0)
    elevator_margin: float = quantity("1", gt=0.0, le=1.0)
    force_weight_horizontal: float = quantity("1", gt=0.0, le=10.0)
    air_data_time_constant: float = quantity("s", ge=0.0, le=60.0)
    gust_feedforward: float = quantity("1", ge=0.0, le=2.0)
    swivel_filter_time_constant: float = quantity("s", ge=0.0, le=60.0)


@dataclass(frozen=True)
class BaselineConfig:
    """The whole ``msg_configs/baseline.yaml`` (SI)."""

    reference: ReferenceConfig
    along_track: AxisLoopConfig
    vertical: VerticalLoopConfig
    pitch: PitchLoopConfig
    allocation: AllocationConfig


def default_baseline_config_path() -> Path:
    """``msg_configs/baseline.yaml`` beside the packages (source tree layout)."""
    return Path(__file__).resolve().parents[2] / "msg_configs" / "baseline.yaml"


def load_baseline_config(path: str | Path | None = None) -> BaselineConfig:
    """Load and check the baseline's YAML (default :func:`default_baseline_config_path`);
    :class:`airship_sim.errors.ConfigError` naming the file and key on any mistake."""
    return load_dataclass(BaselineConfig, path if path is not None
                          else default_baseline_config_path())
