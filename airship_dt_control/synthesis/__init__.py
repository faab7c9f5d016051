"""DT control synthesis: program control on segments (eq. 10, :mod:`.program`), the
terminal conditions S(A) = 0 (eq. 12) and the cost I(A) (eq. 6) with their exact
derivatives (:mod:`.problem`), the SQP solver of (12)-(13) (:mod:`.solver`), the phases
of the closed loop (:mod:`.supervisor`) and the controller that composes them, the
closure of program control (:mod:`.controller`); the settings (:mod:`.config`); and the
conventional baseline it is compared with (:mod:`.baseline`)."""

from .baseline import BaselineConfig, BaselineController, load_baseline_config
from .config import SynthesisConfig, load_synthesis_config
from .controller import DTLandingController
from .factory import KINDS, make_controller
from .problem import LandingProblem
from .program import ProgramLayout

__all__ = ["KINDS", "BaselineConfig", "BaselineController", "DTLandingController",
           "LandingProblem", "ProgramLayout", "SynthesisConfig", "load_baseline_config",
           "load_synthesis_config", "make_controller"]
