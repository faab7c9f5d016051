"""The paper's landing figure: altitude against distance for the program variants.

``paper_figure --out DIR`` (``python -m airship_dt_control.paper_figure``) flies, with
the DT integrator:

* the open-loop variants with the elevator fixed at 0 (``open_loop_mu0.yaml``: thrust
  vector horizontal, mu = 0; ``open_loop_mu90.yaml``: thrust vector down, mu = 90 deg);
* mu_AUT: the DT synthesis (eqs. 10-13, closed loop) of the thrust vector alone, the
  side pair's swivel and lever and the rear engine's lever, with the elevator fixed at
  0 (program degrees (2, 2, -1, 1)), on the default landing scenario. (Without the rear
  engine the side pair alone cannot hold the pitch of a 300 kg heavy NT in the hover:
  the synthesis then meets S(A) = 0 only with programs far outside the limits);
* the full synthesis, thrust vector, elevator and rear engine together (the default
  program), on the same scenario;

and writes ``DIR/landing_variants_altitude_distance.png`` (altitude of the CV [m]
against along-track distance x_E [m], the set distance marked) and
``DIR/landing_variants.json`` (each variant's touchdown figures). A bad scenario file is
an error message and exit code 2, with nothing written; both files are written whole
or not at all.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from airship_sim.errors import ConfigError
from airship_sim.figures import (
    Trajectory,
    altitude_distance_figure,
    open_loop_variants,
    trajectory_of,
)
from airship_sim.scenario import Scenario, load_scenario, scenario_dir
from airship_sim.simulation import SimulationResult, simulate

from .synthesis import DTLandingController, SynthesisConfig
from .synthesis.config import ProgramConfig

__all__ = ["THRUST_VECTOR_ONLY", "Variant", "main", "synthesised_variants"]

#: mu_AUT: the thrust vector's programs only (side swivel and lever, rear lever;
#: the elevator held at 0)
THRUST_VECTOR_ONLY = ProgramConfig(elevator_free=False)
FIGURE_NAME = "landing_variants_altitude_distance.png"
SUMMARY_NAME = "landing_variants.json"


@dataclass(frozen=True)
class Variant:
    """A flown variant: its path and touchdown figures."""

    trajectory: Trajectory
    figures: dict[str, Any]


def _figures(res: SimulationResult) -> dict[str, Any]:
    td = res.touchdown
    if td is None:
        return {"outcome": res.outcome}
    return {"outcome": res.outcome, "touchdown_time_s": td.time,
            "touchdown_sink_rate_mps": float(td.sink_rate),
            "touchdown_along_track_error_m": float(td.along_track_error),
            "touchdown_ground_speed_mps": float(td.ground_speed),
            "touchdown_pitch_deg": math.degrees(float(td.pitch)),
            "within_limits": bool(td.within_limits)}


def synthesised_variants(scenario: Scenario) -> list[Variant]:
    """mu_AUT (thrust vector only) and the full synthesis on ``scenario``."""
    out = []
    for label, config in (("mu_AUT (DT synthesis of the thrust vector, elevator fixed)",
                           SynthesisConfig(program=THRUST_VECTOR_ONLY)),
                          ("DT synthesis: thrust vector, elevator and rear engine",
                           SynthesisConfig())):
        res = simulate(scenario, DTLandingController(scenario, config))
        out.append(Variant(trajectory_of(res, label), _figures(res)))
    return out


def _write_atomic(path: Path, write: Any) -> None:
    """``write(tmp_path)`` then rename onto ``path``: the file is whole or absent."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``--out DIR [--scenario FILE]``."""
    parser = argparse.ArgumentParser(
        prog="paper_figure",
        description="Altitude against distance: mu = 0, mu = 90 deg, the synthesised "
                    "mu_AUT (elevator fixed) and the full DT synthesis.")
    parser.add_argument("--out", type=Path, default=Path("figures"),
                        help="output directory (default ./figures)")
    parser.add_argument("--scenario", type=Path, default=None,
                        help="scenario of the synthesised variants (default "
                             "default_landing)")
    args = parser.parse_args(argv)
    try:
        scenario = load_scenario(args.scenario if args.scenario is not None
                                 else scenario_dir() / "default_landing.yaml")
        open_loop = open_loop_variants()
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    synth = synthesised_variants(scenario)
    trajectories = [*open_loop, *(v.trajectory for v in synth)]
    figure = args.out / FIGURE_NAME
    _write_atomic(figure, lambda p: altitude_distance_figure(
        trajectories, p, target_distance=scenario.landing.target_distance,
        title="Zeppelin NT landing: open-loop variants and DT synthesis"))
    summary = {v.trajectory.label: v.figures for v in synth}
    _write_atomic(args.out / SUMMARY_NAME,
                  lambda p: p.write_text(json.dumps(summary, indent=2) + "\n"))
    for label, figs in summary.items():
        print(f"{label}: {json.dumps(figs)}")
    print(f"wrote {figure} and {args.out / SUMMARY_NAME}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
