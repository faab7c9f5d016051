"""Monte Carlo landing campaign: ``python -m airship_dt_control.campaign``.

Runs a scenario (default ``turbulent_landing``: light Dryden turbulence, W20 = 15 kt, a
1-cosine downdraft and a ballast drop) over N turbulence seeds (default 50) for one or
both controllers (:func:`airship_dt_control.synthesis.factory.make_controller`), in
parallel processes (default: up to 2), with a progress bar, and writes to the output
folder:

- ``runs.csv``: one row per (controller, seed): outcome, touchdown figures, limits hit,
  per-cycle controller time p50/p99 [ms], solves and converged solves, wall time [s],
  error text of a failed run;
- ``statistics.csv`` and ``statistics.md``: per controller (:func:`statistics`);
- ``summary.json``: the campaign (command line, scenario, turbulence, gust penetration,
  seeds, controllers, touchdown limits) and its statistics rows, the input of the table
  generator;
- ``dispersion.png``: touchdown along-track error against sink rate, every controller;
- ``campaign.json``: the arguments, seeds and scenario (to reproduce the campaign).

Seed k of the campaign is the scenario's wind seed ``first_seed + k`` (default first
seed 0), so a campaign is reproducible run by run. Turbulence ``--turbulence`` replaces
the scenario's level (none / light / moderate / severe: W20 = 0 / 15 / 30 / 45 kt);
``--gust-penetration`` how it meets the hull (``point`` or ``hull``).

Figures (frames as :mod:`airship_sim.simulation`): sink rate [m/s] of the lowest gear
point (> 0 down), along-track error [m] of the CV from the target (> 0 beyond), ground
speed [m/s], pitch [deg], touchdown time [s], controller time per cycle [ms] (the
reports' ``solve_ms``: the cycle's wall time). A failure is a run without touchdown (time
limit), one that raised, or one over ``--run-timeout`` seconds of wall time; fractions are
over all n runs, failures counted as outside the limits, each with its 95 % Wilson score
interval (:func:`wilson_interval`).

``landing_campaign --table A/summary.json B/summary.json ... [--table-output F]`` writes
the Markdown table of several campaigns (one column each, in the order given) from their
summaries instead of running anything (:func:`campaign_table`).

Bad arguments print a message and exit with status 2 before anything is written.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import signal
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from airship_sim.control import SolveStatus
from airship_sim.errors import ConfigError
from airship_sim.scenario import Scenario, load_scenario, scenario_dir

from .campaign_stats import (
    STAT_COLUMNS,
    RunResult,
    campaign_table,
    json_safe,
    load_summary,
    plot_dispersion,
    run_row,
    statistics,
    statistics_markdown,
    wilson_interval,
)

__all__ = [
    "CampaignConfig",
    "RunResult",
    "campaign_table",
    "main",
    "parse_args",
    "run_campaign",
    "run_one",
    "statistics",
    "wilson_interval",
    "write_outputs",
]

CONTROLLERS = ("dt", "baseline")
TURBULENCE = ("none", "light", "moderate", "severe")
INTEGRATORS = ("dt", "rk4", "dop853")
DEFAULT_SCENARIO = "turbulent_landing"


@dataclass(frozen=True)
class CampaignConfig:
    """A checked campaign: scenario file, turbulence level, seeds, controllers, workers,
    integrator and output folder."""

    scenario_path: Path
    turbulence: str
    seeds: tuple[int, ...]
    controllers: tuple[str, ...]
    jobs: int
    integrator: str
    output: Path
    progress: bool = True
    #: how the turbulence meets the hull, replacing the scenario's (None: the scenario's)
    gust_penetration: str | None = None
    #: wall-clock limit of one run [s] (None: none); a run over it is a failure
    run_timeout: float | None = None
    #: the command line that made the campaign (recorded in summary.json)
    argv: tuple[str, ...] = ()


# --- one run --------------------------------------------------------------------------------


def campaign_scenario(base: Scenario, seed: int, turbulence: str,
                      gust_penetration: str | None = None) -> Scenario:
    """``base`` with the wind seed and turbulence level of one campaign run (and the gust
    penetration, point or hull, when given)."""
    wind = dataclasses.replace(base.wind, seed=int(seed), turbulence=turbulence)
    if gust_penetration is not None:
        wind = dataclasses.replace(wind, gust_penetration=gust_penetration)
    return dataclasses.replace(base, wind=wind)


class RunTimeoutError(Exception):
    """A run over its wall-clock limit."""


def _on_alarm(signum: int, frame: Any) -> None:
    raise RunTimeoutError


def run_one(kind: str, scenario_path: str, seed: int, turbulence: str,
            integrator: str = "dt", gust_penetration: str | None = None,
            timeout: float | None = None) -> RunResult:
    """Simulate one landing of controller ``kind`` on the scenario file with the given
    wind seed and turbulence; exceptions become a failed :class:`RunResult`, and so does
    a run over ``timeout`` seconds of wall time (a SIGALRM timer, in the main thread of
    the process only; elsewhere the run is not limited)."""
    from airship_dt_control.synthesis.factory import make_controller
    from airship_sim.simulation import simulate

    t0 = time.perf_counter()
    armed = False
    if timeout is not None and timeout > 0 and hasattr(signal, "setitimer"):
        try:
            previous = signal.signal(signal.SIGALRM, _on_alarm)
            signal.setitimer(signal.ITIMER_REAL, float(timeout))
            armed = True
        except ValueError:          # not the main thread
            armed = False
    try:
        sc = campaign_scenario(load_scenario(scenario_path), seed, turbulence,
                               gust_penetration)
        ctl = make_controller(kind, sc)
        res = simulate(sc, ctl, integrator=integrator, record=False)
    except RunTimeoutError:
        return RunResult(kind, seed, "timeout", False, wall_time=time.perf_counter() - t0,
                         error=f"RunTimeoutError: wall time over {timeout:g} s")
    except Exception as exc:  # a failed run is a result of the campaign, not its end
        return RunResult(kind, seed, "error", False, wall_time=time.perf_counter() - t0,
                         error=f"{type(exc).__name__}: {exc}")
    finally:
        if armed:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGALRM, previous)
    reports = list(getattr(ctl, "reports", []))
    ms = np.array([float(getattr(r, "solve_ms", math.nan)) for r in reports])
    ms = ms[np.isfinite(ms)]
    p50 = float(np.percentile(ms, 50)) if ms.size else math.nan
    p99 = float(np.percentile(ms, 99)) if ms.size else math.nan
    status = [str(r.status) for r in reports if hasattr(r, "status")]
    solves = [st for st in status if st != SolveStatus.NONE]
    td = res.touchdown
    base = RunResult(kind, seed, res.outcome, td is not None,
                     limits_hit=tuple(sorted(res.limits_hit)), cycles=len(reports),
                     cycle_ms_p50=p50, cycle_ms_p99=p99, solves=len(solves),
                     converged=sum(1 for st in solves if st == SolveStatus.CONVERGED),
                     wall_time=time.perf_counter() - t0,
                     cycle_ms=tuple(float(v) for v in ms))
    if td is None:
        return base
    return dataclasses.replace(
        base, time=float(td.time), sink_rate=float(td.sink_rate),
        along_track_error=float(td.along_track_error), ground_speed=float(td.ground_speed),
        pitch=float(td.pitch), within_limits=bool(td.within_limits),
        violations=tuple(td.violations))


_Task = tuple[str, str, int, str, str, "str | None", "float | None"]


def _run_task(task: _Task) -> RunResult:
    return run_one(*task)


def run_campaign(cfg: CampaignConfig) -> list[RunResult]:
    """Every (controller, seed) run of ``cfg``, in parallel processes when cfg.jobs > 1,
    sorted by controller (in cfg order) and seed."""
    from tqdm import tqdm

    tasks: list[_Task] = [(k, str(cfg.scenario_path), s, cfg.turbulence, cfg.integrator,
                           cfg.gust_penetration, cfg.run_timeout)
                          for k in cfg.controllers for s in cfg.seeds]
    results: list[RunResult] = []
    bar = tqdm(total=len(tasks), desc="landings", unit="run", disable=not cfg.progress,
               file=sys.stderr)
    try:
        if cfg.jobs <= 1:
            for task in tasks:
                results.append(_run_task(task))
                bar.update()
        else:
            with ProcessPoolExecutor(max_workers=cfg.jobs) as pool:
                futures = [pool.submit(_run_task, task) for task in tasks]
                for fut in as_completed(futures):
                    results.append(fut.result())
                    bar.update()
    finally:
        bar.close()
    order = {k: i for i, k in enumerate(cfg.controllers)}
    results.sort(key=lambda r: (order[r.controller], r.seed))
    return results


def write_outputs(cfg: CampaignConfig, results: Sequence[RunResult],
                  scenario: Scenario) -> dict[str, Path]:
    """Write runs.csv, statistics.csv/.md, summary.json, dispersion.png and campaign.json
    into cfg.output (created); returns their paths by name."""
    out = cfg.output
    out.mkdir(parents=True, exist_ok=True)
    tl = scenario.touchdown_limits
    rows = statistics(results, tl.max_sink_rate, tl.max_along_track_error)
    paths = {"runs": out / "runs.csv", "statistics_csv": out / "statistics.csv",
             "statistics_md": out / "statistics.md", "summary": out / "summary.json",
             "dispersion": out / "dispersion.png", "campaign": out / "campaign.json"}
    run_rows = [run_row(r) for r in results]
    with paths["runs"].open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(run_rows[0]) if run_rows else ["controller"])
        w.writeheader()
        w.writerows(run_rows)
    with paths["statistics_csv"].open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=[c for c, _ in STAT_COLUMNS])
        w.writeheader()
        w.writerows(rows)
    penetration = cfg.gust_penetration or scenario.wind.gust_penetration
    title = (f"{scenario.name}, turbulence {cfg.turbulence} ({penetration} gusts), seeds "
             f"{cfg.seeds[0]}..{cfg.seeds[-1]} ({len(cfg.seeds)}), integrator "
             f"{cfg.integrator}")
    limits = (f"Limits: sink <= {tl.max_sink_rate:g} m/s, |along-track error| <= "
              f"{tl.max_along_track_error:g} m, |ground speed| <= {tl.max_ground_speed:g} "
              f"m/s, |pitch| <= {math.degrees(tl.max_pitch):g} deg.")
    md = statistics_markdown(rows, title)
    md += (f"\n{limits} Fractions over all n runs (failures count as outside), _lo/_hi "
           f"their 95 % Wilson interval; means, p95 and max over the touchdowns; cycle "
           f"times over every cycle.\n")
    paths["statistics_md"].write_text(md, encoding="utf-8")
    plot_dispersion(results, paths["dispersion"], tl.max_sink_rate,
                    tl.max_along_track_error, title)
    meta = {"scenario": str(cfg.scenario_path), "scenario_name": scenario.name,
            "turbulence": cfg.turbulence, "gust_penetration": penetration,
            "seeds": list(cfg.seeds),
            "controllers": list(cfg.controllers), "integrator": cfg.integrator,
            "jobs": cfg.jobs}
    paths["campaign"].write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    summary = {**meta, "name": out.name, "command": ["landing_campaign", *cfg.argv],
               "run_timeout_s": cfg.run_timeout,
               "limits": {"max_sink_rate_mps": tl.max_sink_rate,
                          "max_along_track_error_m": tl.max_along_track_error,
                          "max_ground_speed_mps": tl.max_ground_speed,
                          "max_pitch_deg": math.degrees(tl.max_pitch)},
               "statistics": rows}
    paths["summary"].write_text(json.dumps(json_safe(summary), indent=2) + "\n",
                                encoding="utf-8")
    return paths


# --- command line ---------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="landing_campaign",
        description="Monte Carlo landing campaign over turbulence seeds: statistics table "
                    "(CSV, Markdown, summary.json) and touchdown dispersion plot per "
                    "controller; or, with --table, the Markdown table of several "
                    "campaigns from their summary.json files.")
    p.add_argument("--scenario", default=DEFAULT_SCENARIO,
                   help="scenario YAML file, or a name in msg_configs/scenarios/ "
                        f"(default {DEFAULT_SCENARIO})")
    p.add_argument("--turbulence", choices=TURBULENCE, default="light",
                   help="Dryden level replacing the scenario's (default light)")
    p.add_argument("--gust-penetration", choices=("point", "hull"), default=None,
                   help="how the turbulence meets the hull, replacing the scenario's: a "
                        "point gust (docs/physics.md) or the hull mean of a frozen field")
    p.add_argument("--seeds", type=int, default=50, help="number of seeds (default 50)")
    p.add_argument("--first-seed", type=int, default=0,
                   help="wind seed of the first run (default 0); run k uses first + k")
    p.add_argument("--controllers", nargs="+", choices=CONTROLLERS, default=list(CONTROLLERS),
                   help="controllers to fly (default: dt baseline)")
    p.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                   help="parallel processes (default min(2, cores))")
    p.add_argument("--integrator", choices=INTEGRATORS, default="dt",
                   help="simulation integrator (default dt)")
    p.add_argument("--run-timeout", type=float, default=None,
                   help="wall-clock limit of one run [s]; a run over it counts as a "
                        "failure (default: none)")
    p.add_argument("--output", "-o", default=None,
                   help="output folder (default campaign_<scenario>_<turbulence>)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--table", nargs="+", default=None, metavar="SUMMARY",
                   help="write the table of these campaigns' summary.json files (in "
                        "order) instead of running a campaign")
    p.add_argument("--table-output", default=None,
                   help="with --table: the Markdown file to write (default: print)")
    return p


def _resolve_scenario(text: str) -> Path:
    p = Path(text)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    return scenario_dir() / f"{text}.yaml"


def parse_args(argv: Sequence[str] | None = None) -> CampaignConfig:
    """The checked :class:`CampaignConfig` of the command line; SystemExit(2) with a
    message on a bad argument (argparse's own, or a scenario that does not load)."""
    parser = _parser()
    args = list(sys.argv[1:] if argv is None else argv)
    a = parser.parse_args(args)
    if a.seeds < 1:
        parser.error(f"--seeds must be at least 1, got {a.seeds}")
    if a.first_seed < 0:
        parser.error(f"--first-seed must be at least 0, got {a.first_seed}")
    if a.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {a.jobs}")
    if a.run_timeout is not None and not a.run_timeout > 0:
        parser.error(f"--run-timeout must be positive, got {a.run_timeout:g}")
    path = _resolve_scenario(a.scenario)
    if not path.is_file():
        parser.error(f"--scenario: no scenario file {str(path)!r}")
    try:
        sc = load_scenario(path)
    except ConfigError as exc:
        parser.error(f"--scenario: {exc}")
    out = Path(a.output) if a.output else Path(f"campaign_{sc.name}_{a.turbulence}")
    if out.exists() and not out.is_dir():
        parser.error(f"--output: {str(out)!r} exists and is not a folder")
    controllers = tuple(dict.fromkeys(a.controllers))
    return CampaignConfig(scenario_path=path, turbulence=a.turbulence,
                          seeds=tuple(range(a.first_seed, a.first_seed + a.seeds)),
                          controllers=controllers, jobs=a.jobs, integrator=a.integrator,
                          output=out, progress=not a.no_progress,
                          gust_penetration=a.gust_penetration, run_timeout=a.run_timeout,
                          argv=tuple(args))


def table_main(files: Sequence[str], output: str | None) -> int:
    """``--table``: the campaign table of ``files`` printed or written to ``output``;
    2 with a message when a file is not a campaign summary."""
    try:
        summaries = [load_summary(f) for f in files]
    except ValueError as exc:
        print(f"landing_campaign: error: --table: {exc}", file=sys.stderr)
        return 2
    text = campaign_table(summaries, sources=list(files))
    if output:
        Path(output).parent.mkdir(parents=True, exist_ok=True)
        Path(output).write_text(text, encoding="utf-8")
        print(f"table: {output}")
    else:
        print(text, end="")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the campaign of the command line (or write the table of ``--table``); prints
    the Markdown table and the paths."""
    args = list(sys.argv[1:] if argv is None else argv)
    pre = _parser().parse_known_args(args)[0]
    if pre.table:
        return table_main(pre.table, pre.table_output)
    cfg = parse_args(args)
    scenario = load_scenario(cfg.scenario_path)
    t0 = time.perf_counter()
    results = run_campaign(cfg)
    paths = write_outputs(cfg, results, scenario)
    print(paths["statistics_md"].read_text(encoding="utf-8"))
    for name, p in paths.items():
        print(f"{name}: {p}")
    wall = time.perf_counter() - t0
    print(f"{len(results)} runs in {wall:.1f} s ({wall * cfg.jobs / max(len(results), 1):.1f} "
          f"s of a process per landing, {cfg.jobs} processes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
