"""DT control synthesis: program control (eq. 10), terminal equations S(A) = 0 (eq. 12),
the cost I(A) (eq. 6) in spectral form (eq. 3), optimality dI/dA = 0 (eq. 13), the
solver and the closed-loop landing law (closure of program control)."""

from .controller import CycleReport, DTLandingController, SynthesisConfig
from .problem import LandingProblem, ProgramLayout, SynthesisWeights

__all__ = ["CycleReport", "DTLandingController", "LandingProblem", "ProgramLayout",
           "SynthesisConfig", "SynthesisWeights"]
