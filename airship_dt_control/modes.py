"""The cycle modes the landing controllers report (``CycleReport.mode``, the campaign's
tables, the controller node's diagnostics).

A light module (no engine, no numba), so that the campaign and the ROS adapter, which
import the synthesis package lazily, can name the modes without loading it.
"""

from __future__ import annotations

__all__ = ["APPROACH", "FINAL_DESCENT", "FORCED_FAILURE", "HOLD", "HOVER", "NOMINAL_MODES",
           "NOT_CONVERGED", "OK", "PROGRAM", "SOLVED", "TERMINAL_HOLD", "TRACKING"]

# -- the DT controller (airship_dt_control.synthesis.controller) ------------------------
#: a cycle whose solve met the tolerances of (12) and (13)
SOLVED = "SOLVED"
#: a real-time-iteration cycle whose residual is within ``tracking_tol``
TRACKING = "TRACKING"
#: a solve that ended outside its tolerances (its program is still applied)
NOT_CONVERGED = "NOT_CONVERGED"
#: a failed solve: the last good program is kept, within its limits
HOLD = "HOLD"
#: the test hook's forced solver failure, handled like HOLD
FORCED_FAILURE = "FORCED_FAILURE"
#: between solves: the current program flies the ship
PROGRAM = "PROGRAM"
#: the last ``terminal_hold`` seconds, flown by the program as it stands
TERMINAL_HOLD = "TERMINAL_HOLD"
#: the terminal descent's feedback law flies the ship (both controllers)
FINAL_DESCENT = "FINAL_DESCENT"

# -- the baseline glide-path tracker (airship_dt_control.synthesis.baseline) ------------
#: tracking the along-track and altitude quintics
APPROACH = "APPROACH"
#: over the set distance, on the altitude quintic
HOVER = "HOVER"

#: a controller that reports no mode of its own
OK = "OK"

#: the modes of a landing that goes as designed (every nominal landing ends in
#: FINAL_DESCENT). Any other mode (NOT_CONVERGED, HOLD, FORCED_FAILURE or one this list
#: does not know) is worth a warning.
NOMINAL_MODES = frozenset({OK, SOLVED, TRACKING, PROGRAM, TERMINAL_HOLD, FINAL_DESCENT,
                           APPROACH, HOVER})
