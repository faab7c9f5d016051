"""The phases of the closed loop and their transitions, as pure functions.

- ``COLD_START``: no program yet; the first solve runs to convergence from the
  actuators' current settings.
- ``TRACKING``: every cycle re-solves (12)-(13) from the current state, warm-started
  from the last program (the closure of program control).
- ``FROZEN``: the time to go to the planned touchdown is shorter than the actuators'
  time to act (``freeze_time``: the engines' lag and the swivel's rate): the last
  converged program is flown as it stands, held at its touchdown values after T.
- ``REPLAN``: the planned touchdown passed by ``overrun_grace`` without contact (a
  gust held the ship up), or ``replan_after`` cycles in a row ended with ||S||_inf above
  ``lost_constraint_norm`` (the warm start no longer leads to a program that meets the
  terminal conditions): a fresh solve from the current state as at a cold start, then
  ``TRACKING`` again.
"""

from __future__ import annotations

from enum import StrEnum

from .config import SupervisorConfig

__all__ = ["Phase", "next_phase"]


class Phase(StrEnum):
    COLD_START = "COLD_START"
    TRACKING = "TRACKING"
    FROZEN = "FROZEN"
    REPLAN = "REPLAN"


def next_phase(phase: Phase, t: float, t_land: float, config: SupervisorConfig) -> Phase:
    """The phase of the cycle at time t [s], given the last cycle's phase and the current
    program's touchdown time T [s]."""
    if phase in (Phase.COLD_START, Phase.REPLAN):
        return phase
    if phase is Phase.FROZEN:
        return Phase.REPLAN if t > t_land + config.overrun_grace else Phase.FROZEN
    if t_land - t < config.freeze_time:
        return Phase.FROZEN
    return Phase.TRACKING


def after_solve(phase: Phase, usable: bool, lost_cycles: int = 0,
                config: SupervisorConfig | None = None) -> Phase:
    """The phase after a solve in ``phase``: a cold start or re-plan whose program can be
    flown (its propagation succeeded; the tracking cycles carry on its iterations) hands
    over to tracking; one that failed is tried again next cycle. Tracking re-plans after
    ``config.replan_after`` lost cycles in a row (``lost_cycles``)."""
    if phase in (Phase.COLD_START, Phase.REPLAN):
        return Phase.TRACKING if usable else phase
    if config is not None and lost_cycles >= config.replan_after:
        return Phase.REPLAN
    return phase
