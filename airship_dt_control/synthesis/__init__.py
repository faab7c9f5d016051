"""DT control synthesis: program control (eq. 10), terminal equations S(A) = 0 (eq. 12),
the cost I(A) (eq. 6) in spectral form (eq. 3), optimality dI/dA = 0 (eq. 13), the
solver and the closed-loop landing law (closure of program control); and the
conventional baseline it is compared with."""

from .baseline import BaselineConfig, BaselineController, load_baseline_config
from .controller import CycleReport, DTLandingController, SynthesisConfig, load_synthesis_config
from .factory import KINDS, make_controller
from .problem import LandingProblem, ProgramLayout, SynthesisWeights

__all__ = ["KINDS", "BaselineConfig", "BaselineController", "CycleReport",
           "DTLandingController", "LandingProblem", "ProgramLayout", "SynthesisConfig",
           "SynthesisWeights", "load_baseline_config", "load_synthesis_config",
           "make_controller"]
