"""Settings of the DT landing controller, one frozen dataclass per part.

``msg_configs/synthesis.yaml`` holds one section per dataclass below, key for key
(:func:`load_synthesis_config`); every default is written once, here, and the file
states the deployed values with their units. An unknown or missing key, a wrong unit
or an out-of-range value is a ConfigError naming the file and the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from airship_sim.config import integer, load_dataclass, quantity
from airship_sim.scenario import scenario_dir

__all__ = ["CostWeights", "DisturbanceConfig", "ProgramConfig", "SolverConfig",
           "SupervisorConfig", "SynthesisConfig", "TouchdownConfig", "load_synthesis_config"]


@dataclass(frozen=True)
class ProgramConfig:
    """The program family u_i(tau, A_i) of eq. 10: on each segment of the horizon each
    command channel is a Bernstein polynomial of this degree in the segment's normalised
    time tau in [0, 1], continuous at the segment boundaries (eq. 7). The degrees fix
    the compiled synthesis model."""

    side_swivel_degree: int = integer(ge=1, le=6, default=2)
    side_lever_degree: int = integer(ge=1, le=6, default=2)
    elevator_degree: int = integer(ge=1, le=6, default=1)
    rear_lever_degree: int = integer(ge=1, le=6, default=1)
    #: False: the elevator is held at 0 (its coefficients bounded to 0; the paper's
    #: mu_AUT variant, the thrust vector alone)
    elevator_free: bool = True
    #: the last segment, [last boundary, T], is kept at least this long [s]
    min_last_segment: float = quantity("s", gt=0.0, le=600.0, default=10.0)
    #: on the last segment (hover and final descent) the side swivel stays at least this
    #: far up [rad] (0 forward, pi/2 up): the thrust line keeps its vertical authority
    final_swivel_min: float = quantity("rad", ge=0.0, le=3.2, default=math.radians(60.0))

    @property
    def degrees(self) -> tuple[int, int, int, int]:
        return (self.side_swivel_degree, self.side_lever_degree, self.elevator_degree,
                self.rear_lever_degree)


@dataclass(frozen=True)
class CostWeights:
    """Weights of the cost I = G + integral of Phi (eq. 6).

    Control part of Phi, integrated exactly over each segment of the program:
    ``lever`` (side lever^2 + rear lever^2), ``elevator`` (elevator / limit)^2,
    ``swivel_rate`` (d mu / dt / rate limit)^2, ``lever_rate`` ((d lever / dt)^2 +
    (d rear lever / dt)^2) [s^2]. State part of Phi, integrated spectrally (eq. 3) along
    the predicted path: ``pitch_rate`` q^2 [s^2/rad^2], ``pitch`` theta^2 [1/rad^2],
    ``sink`` (dh/dt)^2 [s^2/m^2], ``acceleration`` (du/dt^2 + dw/dt^2) [s^4/m^2],
    ``clearance`` sum over the gear points of 1 / (1 + exp(h_k / ``clearance_height``)),
    h_k the point's height above the field [m] (the ground as a smooth, bounded barrier
    along the path: the terminal conditions put the gear on it only at T), ``approach`` (dx_E/dt)^2
    times the sum over the gear points of 1 / (1 + exp(h_k / ``approach_height``))
    [s^2/m^2]
    (ground speed near the ground, where a gust's push has the least room to be
    corrected).
    ``schedule``: 1/2 w (T - T_s)^2 [1/s^2], T the free touchdown time, T_s the
    scenario's landing time.
    Terminal part G: ``terminal_pitch_rate`` q(T)^2 [s^2/rad^2]. ``proximal``: the
    weight of the squared change of the program from the previous cycle's, relative to
    each channel's range (a damping of the SQP steps, zero at a solution)."""

    lever: float = quantity("1", ge=0.0, default=0.01)
    elevator: float = quantity("1", ge=0.0, default=0.1)
    swivel_rate: float = quantity("1", ge=0.0, default=0.1)
    lever_rate: float = quantity("1", ge=0.0, default=1.0)
    pitch_rate: float = quantity("1", ge=0.0, default=100.0)
    pitch: float = quantity("1", ge=0.0, default=30.0)
    sink: float = quantity("1", ge=0.0, default=0.1)
    acceleration: float = quantity("1", ge=0.0, default=100.0)
    clearance: float = quantity("1", ge=0.0, default=0.3)
    clearance_height: float = quantity("m", gt=0.0, default=1.5)
    approach: float = quantity("1", ge=0.0, default=1.0)
    approach_height: float = quantity("m", gt=0.0, default=5.0)
    schedule: float = quantity("1", ge=0.0, default=0.1)
    terminal_pitch_rate: float = quantity("1", ge=0.0, default=1000.0)
    proximal: float = quantity("1", ge=0.0, default=1e-4)


@dataclass(frozen=True)
class TouchdownConfig:
    """The terminal conditions S(A) = 0 of eq. 12 at the touchdown time T: the lowest
    gear point at height 0, the sink rate ``sink_rate`` [m/s], the CV over the set
    distance, no ground speed, level pitch. ``pitch_scale`` [rad] and ``speed_scale``
    [m/s] and ``distance_scale`` [m] scale the rows of S to comparable sizes (the
    tolerances apply to the scaled rows)."""

    sink_rate: float = quantity("m/s", ge=0.0, le=1.0, default=0.08)
    distance_scale: float = quantity("m", gt=0.0, default=1.0)
    speed_scale: float = quantity("m/s", gt=0.0, default=0.1)
    pitch_scale: float = quantity("rad", gt=0.0, default=0.01)


@dataclass(frozen=True)
class SolverConfig:
    """The SQP solver of (12)-(13): the QP subproblems (daqp) keep the actuator limits
    as linear constraints on the Bernstein coefficients."""

    planning_tol: float = quantity("1", gt=0.0, lt=1e-3, default=1e-9)
    #: ||S||_inf of the scaled rows at convergence
    constraint_tol: float = quantity("1", gt=0.0, default=1e-2)
    #: ||dL/dA||_inf at convergence, relative to max(1, ||dI/dA||_inf)
    optimality_tol: float = quantity("1", gt=0.0, default=1e-3)
    #: SQP iterations of a tracking cycle, and its budget of propagations (the cycle's
    #: time budget, counted so that a replay gives the same commands on any machine)
    max_iterations: int = integer(ge=1, le=100, default=4)
    max_evaluations: int = integer(ge=1, le=100, default=3)
    #: SQP iterations of a cold start (the first cycle, a re-plan)
    cold_max_iterations: int = integer(ge=1, le=1000, default=300)
    line_search_trials: int = integer(ge=1, le=30, default=8)
    #: the trust region's largest radius, relative to each channel's range and to 10 s
    #: for T: in a tracking cycle, and in a cold start
    trust_radius: float = quantity("1", gt=0.0, le=10.0, default=0.1)
    cold_radius: float = quantity("1", gt=0.0, le=10.0, default=0.25)
    #: added to the Hessian's diagonal (relative to its largest diagonal entry)
    regularisation: float = quantity("1", ge=0.0, default=1e-9)
    #: weight of the violation of S in the elastic QP (used when the QP is infeasible)
    elastic_weight: float = quantity("1", gt=0.0, default=1e4)


@dataclass(frozen=True)
class SupervisorConfig:
    """Phases of the closed loop (:mod:`.supervisor`)."""

    #: with less time to go than this [s] the actuators (engine lag, swivel rate) can no
    #: longer act on the touchdown: the last converged program is flown as it stands
    freeze_time: float = quantity("s", ge=0.0, le=60.0, default=2.5)
    #: the planned touchdown passed by this long [s] without contact: plan afresh
    overrun_grace: float = quantity("s", ge=0.0, le=60.0, default=3.0)
    #: a fresh plan starts with its touchdown at least this far ahead [s]
    replan_horizon: float = quantity("s", gt=0.0, le=600.0, default=15.0)
    #: a tracking cycle that ends with ||S||_inf (scaled rows) above this is lost ...
    lost_constraint_norm: float = quantity("1", gt=0.0, default=1.0)
    #: ... and this many lost cycles in a row start a fresh plan
    replan_after: int = integer(ge=1, le=1000, default=5)


@dataclass(frozen=True)
class DisturbanceConfig:
    """The plan's one input from measurements besides the state: the wind it assumes
    along the horizon (earth axes), the measured wind (air data) through a first-order
    low-pass of this time constant [s], started at the scenario's mean wind; the
    estimate of the slowly varying part of the air's motion (0: the measured wind)."""

    wind_time_constant: float = quantity("s", ge=0.0, le=600.0, default=10.0)


@dataclass(frozen=True)
class SynthesisConfig:
    """All settings of the DT landing controller (``msg_configs/synthesis.yaml``)."""

    program: ProgramConfig = field(default_factory=ProgramConfig)
    cost: CostWeights = field(default_factory=CostWeights)
    touchdown: TouchdownConfig = field(default_factory=TouchdownConfig)
    solver: SolverConfig = field(default_factory=SolverConfig)
    supervisor: SupervisorConfig = field(default_factory=SupervisorConfig)
    disturbance: DisturbanceConfig = field(default_factory=DisturbanceConfig)


def load_synthesis_config(path: str | Path | None = None) -> SynthesisConfig:
    """The settings of a YAML file (default ``msg_configs/synthesis.yaml``), validated."""
    file = Path(path) if path is not None else scenario_dir().parent / "synthesis.yaml"
    return load_dataclass(SynthesisConfig, file)
