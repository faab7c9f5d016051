"""Figures of the paper: landing trajectories, altitude against distance.

``python -m airship_sim.figures open-loop --out DIR`` simulates the paper's open-loop
variants with the elevator fixed (``msg_configs/scenarios/open_loop_mu0.yaml``: thrust
vector horizontal, mu = 0; ``open_loop_mu90.yaml``: thrust vector down, mu = 90 deg) with
the DT integrator and writes ``DIR/open_loop_altitude_distance.png``. The synthesised
mu_AUT variant joins through :func:`altitude_distance_figure`'s extra labelled
trajectories. A bad scenario file, or one without an ``open_loop`` section, is an
error message and exit code 2, with nothing written.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .errors import ConfigError
from .scenario import load_scenario, scenario_dir
from .simulation import IDX, SimulationResult, simulate

__all__ = ["Trajectory", "altitude_distance_figure", "main", "open_loop_variants",
           "trajectory_of"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Trajectory:
    """A labelled path: along-track distance x_E [m] and altitude of the CV [m]."""

    label: str
    distance: FloatArray
    altitude: FloatArray


def trajectory_of(result: SimulationResult, label: str) -> Trajectory:
    """The (x_E, h = -z_E) path of a simulation result."""
    return Trajectory(label, result.states[:, IDX["x_e"]].copy(),
                      -result.states[:, IDX["z_e"]].copy())


def open_loop_variants(files: Sequence[Path] | None = None) -> list[Trajectory]:
    """Simulate the open-loop variants (mu = 0 and mu = 90 deg by default)."""
    paths = list(files) if files else [scenario_dir() / "open_loop_mu0.yaml",
                                       scenario_dir() / "open_loop_mu90.yaml"]
    labels = {"open_loop_mu0": "mu = 0 deg (thrust horizontal)",
              "open_loop_mu90": "mu = 90 deg (thrust down)"}
    scenarios = [load_scenario(p) for p in paths]  # all validated before any run
    for sc in scenarios:
        if sc.open_loop is None:
            raise ConfigError(sc.file, "open_loop", "expected an open_loop section (the "
                              "fixed commands of an open-loop variant); this scenario has "
                              "none")
    out = []
    for sc in scenarios:
        res = simulate(sc)
        out.append(trajectory_of(res, labels.get(sc.name, sc.name)))
    return out


def altitude_distance_figure(trajectories: Sequence[Trajectory], path: Path, *,
                             target_distance: float | None = None,
                             title: str = "Airship landing, elevator fixed") -> Path:
    """Write a PNG of altitude [m] against along-track distance [m] of the trajectories
    (any number, each labelled; e.g. the mu_AUT synthesis added later)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8.0, 4.5), dpi=120)
    for tr in trajectories:
        (line,) = ax.plot(tr.distance, tr.altitude, label=tr.label)
        ax.plot(tr.distance[-1:], tr.altitude[-1:], "o", color=line.get_color(), ms=4)
    if target_distance is not None:
        ax.axvline(target_distance, color="k", ls=":", lw=1, label="set distance")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("distance along track x_E [m]")
    ax.set_ylabel("altitude of the CV [m]")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``open-loop --out DIR [--scenario FILE ...]``."""
    parser = argparse.ArgumentParser(prog="airship_sim.figures",
                                     description="Figures of the airship landing.")
    sub = parser.add_subparsers(dest="figure", required=True)
    ol = sub.add_parser("open-loop", help="mu = 0 and mu = 90 deg, elevator fixed")
    ol.add_argument("--out", type=Path, required=True, help="output directory")
    ol.add_argument("--scenario", type=Path, action="append",
                    help="scenario files instead of the two defaults")
    args = parser.parse_args(argv)
    try:
        trajectories = open_loop_variants(args.scenario)
        target = load_scenario(args.scenario[0] if args.scenario else
                               scenario_dir() / "open_loop_mu0.yaml").landing.target_distance
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    path = altitude_distance_figure(trajectories, args.out / "open_loop_altitude_distance.png",
                                    target_distance=target)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
