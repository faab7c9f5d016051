"""One entry point for the landing controllers: :func:`make_controller`.

``make_controller(kind, scenario)`` returns a controller with the offline interface of
:func:`airship_sim.simulation.simulate` (``controller(t, state, info) -> Command``) and a
``reports`` list whose entries carry ``solve_ms`` [ms] and ``mode`` (for the campaign's
side-by-side report):

- ``"dt"``: :class:`~airship_dt_control.synthesis.controller.DTLandingController`, the
  closure of program control on the DT engine (eqs. 10-13 of the seed paper);
- ``"baseline"``: :class:`~airship_dt_control.synthesis.baseline.BaselineController`, the
  conventional glide-path tracker (gains in ``msg_configs/baseline.yaml``).

The ROS adapter (:func:`airship_dt_control.ros.controllers.build_controller`) finds the
baseline by the name ``BaselineController`` in the baseline module; both paths build the
same objects.
"""

from __future__ import annotations

from typing import Any

from airship_sim.scenario import Scenario

__all__ = ["KINDS", "make_controller"]

#: The controller kinds :func:`make_controller` builds.
KINDS: tuple[str, ...] = ("dt", "baseline")


def make_controller(kind: str, scenario: Scenario) -> Any:
    """The landing controller ``kind`` (one of :data:`KINDS`) for ``scenario``, with its
    default configuration. ValueError naming the kinds for anything else."""
    if kind == "dt":
        from .controller import DTLandingController

        return DTLandingController(scenario)
    if kind == "baseline":
        from .baseline import BaselineController

        return BaselineController(scenario)
    raise ValueError(f"controller kind must be one of {', '.join(KINDS)}, got {kind!r}")
