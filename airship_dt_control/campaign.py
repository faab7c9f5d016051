"""Monte Carlo landing campaign: ``python -m airship_dt_control.campaign``.

Runs a scenario (default ``turbulent_landing``: light Dryden turbulence, W20 = 15 kt, a
1-cosine downdraft and a ballast drop) over N turbulence seeds (default 50) for one or
both controllers (:func:`airship_dt_control.synthesis.factory.make_controller`), in
parallel processes (default: up to 2), with a progress bar, and writes to the output
folder:

- ``runs.csv``: one row per (controller, seed): outcome, touchdown figures, limits hit,
  per-cycle solve time p50/p99 [ms], wall time [s], error text of a failed run;
- ``statistics.csv`` and ``statistics.md``: per controller (:func:`statistics`);
- ``dispersion.png``: touchdown along-track error against sink rate, every controller;
- ``campaign.json``: the arguments, seeds and scenario (to reproduce the campaign).

Seed k of the campaign is the scenario's wind seed ``first_seed + k`` (default first
seed 0), so a campaign is reproducible run by run. Turbulence ``--turbulence`` replaces
the scenario's level (none / light / moderate / severe: W20 = 0 / 15 / 30 / 45 kt).

Figures (frames as :mod:`airship_sim.simulation`): sink rate [m/s] of the lowest gear
point (> 0 down), along-track error [m] of the CV from the target (> 0 beyond), ground
speed [m/s], pitch [deg]. A failure is a run without touchdown (time limit) or one that
raised; fractions are over all n runs, failures counted as outside the limits.

Bad arguments print a message and exit with status 2 before anything is written.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import sys
import time
from collections import Counter
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from airship_dt_control.modes import FINAL_DESCENT
from airship_sim.errors import ConfigError
from airship_sim.scenario import Scenario, load_scenario, scenario_dir

__all__ = [
    "CampaignConfig",
    "RunResult",
    "main",
    "parse_args",
    "run_campaign",
    "run_one",
    "statistics",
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



@dataclass
class RunResult:
    """One landing of the campaign (SI, pitch in rad; NaN where there is no touchdown)."""

    controller: str
    seed: int
    outcome: str
    touchdown: bool
    time: float = math.nan
    sink_rate: float = math.nan
    along_track_error: float = math.nan
    ground_speed: float = math.nan
    pitch: float = math.nan
    within_limits: bool = False
    violations: tuple[str, ...] = ()
    limits_hit: tuple[str, ...] = ()
    cycles: int = 0
    solve_ms_p50: float = math.nan
    solve_ms_p99: float = math.nan
    final_descent_time: float = math.nan
    final_descent_end: str = ""
    wall_time: float = math.nan
    error: str = ""

    @property
    def failed(self) -> bool:
        """No touchdown (time limit) or the run raised."""
        return not self.touchdown


# --- one run --------------------------------------------------------------------------------


def campaign_scenario(base: Scenario, seed: int, turbulence: str,
                      gust_penetration: str | None = None) -> Scenario:
    """``base`` with the wind seed and turbulence level of one campaign run (and the gust
    penetration, point or hull, when given)."""
    wind = dataclasses.replace(base.wind, seed=int(seed), turbulence=turbulence)
    if gust_penetration is not None:
        wind = dataclasses.replace(wind, gust_penetration=gust_penetration)
    return dataclasses.replace(base, wind=wind)


def run_one(kind: str, scenario_path: str, seed: int, turbulence: str,
            integrator: str = "dt", gust_penetration: str | None = None) -> RunResult:
    """Simulate one landing of controller ``kind`` on the scenario file with the given
    wind seed and turbulence; exceptions become a failed :class:`RunResult`."""
    from airship_dt_control.synthesis.factory import make_controller
    from airship_sim.simulation import simulate

    t0 = time.perf_counter()
    try:
        sc = campaign_scenario(load_scenario(scenario_path), seed, turbulence,
                               gust_penetration)
        ctl = make_controller(kind, sc)
        res = simulate(sc, ctl, integrator=integrator, record=False)
    except Exception as exc:  # a failed run is a result of the campaign, not its end
        return RunResult(kind, seed, "error", False, wall_time=time.perf_counter() - t0,
                         error=f"{type(exc).__name__}: {exc}")
    reports = list(getattr(ctl, "reports", []))
    descent = [r for r in reports if getattr(r, "mode", "") == FINAL_DESCENT]
    ms = np.array([float(getattr(r, "solve_ms", math.nan)) for r in reports
                   if getattr(r, "mode", "") != FINAL_DESCENT])
    ms = ms[np.isfinite(ms)]
    p50 = float(np.percentile(ms, 50)) if ms.size else math.nan
    p99 = float(np.percentile(ms, 99)) if ms.size else math.nan
    td = res.touchdown
    end = float(td.time) if td is not None else float(res.t[-1])
    base = RunResult(kind, seed, res.outcome, td is not None,
                     limits_hit=tuple(sorted(res.limits_hit)), cycles=int(ms.size),
                     solve_ms_p50=p50, solve_ms_p99=p99,
                     final_descent_time=end - descent[0].time if descent else math.nan,
                     final_descent_end=_descent_case(descent[-1]) if descent else "",
                     wall_time=time.perf_counter() - t0)
    if td is None:
        return base
    return dataclasses.replace(
        base, time=float(td.time), sink_rate=float(td.sink_rate),
        along_track_error=float(td.along_track_error), ground_speed=float(td.ground_speed),
        pitch=float(td.pitch), within_limits=bool(td.within_limits),
        violations=tuple(td.violations))


def _descent_case(report: Any) -> str:
    """The final descent's case in its report (the DT controller's ``descent_case``),
    or ``"final_descent"`` when it names none (the baseline's)."""
    return str(getattr(report, "descent_case", "")) or "final_descent"


def _run_task(task: tuple[str, str, int, str, str, str | None]) -> RunResult:
    return run_one(*task)


def run_campaign(cfg: CampaignConfig) -> list[RunResult]:
    """Every (controller, seed) run of ``cfg``, in parallel processes when cfg.jobs > 1,
    sorted by controller (in cfg order) and seed."""
    from tqdm import tqdm

    tasks = [(k, str(cfg.scenario_path), s, cfg.turbulence, cfg.integrator,
              cfg.gust_penetration) for k in cfg.controllers for s in cfg.seeds]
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


# --- statistics -----------------------------------------------------------------------------

#: The statistics columns, in order (name, unit).
STAT_COLUMNS: tuple[tuple[str, str], ...] = (
    ("controller", ""), ("n", ""), ("failures", ""), ("touchdowns", ""),
    ("sink_mean", "m/s"), ("sink_p95", "m/s"), ("sink_max", "m/s"),
    ("frac_sink_ok", "1"),
    ("along_abs_mean", "m"), ("along_abs_p95", "m"), ("along_abs_max", "m"),
    ("frac_along_ok", "1"),
    ("ground_speed_abs_mean", "m/s"), ("ground_speed_abs_max", "m/s"),
    ("pitch_abs_mean", "deg"), ("pitch_abs_max", "deg"),
    ("frac_within_limits", "1"), ("runs_limits_hit", ""), ("limits_hit", ""),
    ("touchdown_time_mean", "s"), ("final_descent_time_mean", "s"),
    ("final_descent_ends", ""), ("solve_ms_p50", "ms"), ("solve_ms_p99", "ms"),
)


def _stat(values: Sequence[float], how: str) -> float:
    v = np.asarray([x for x in values if math.isfinite(x)], dtype=float)
    if v.size == 0:
        return math.nan
    if how == "mean":
        return float(np.mean(v))
    if how == "max":
        return float(np.max(v))
    return float(np.percentile(v, 95))


def _counts(names: Iterable[str]) -> str:
    """``"a 3 b 1"``: how often each non-empty name occurs, most frequent first;
    ``"-"`` when there is none."""
    tally = Counter(n for n in names if n)
    return " ".join(f"{n} {c}" for n, c in tally.most_common()) if tally else "-"


def _by_controller(results: Sequence[RunResult]) -> dict[str, list[RunResult]]:
    """The runs of each controller, controllers in order of appearance."""
    out: dict[str, list[RunResult]] = {}
    for r in results:
        out.setdefault(r.controller, []).append(r)
    return out


def statistics(results: Sequence[RunResult], max_sink: float,
               max_along: float) -> list[dict[str, Any]]:
    """One row per controller (in order of appearance): n, failures, touchdowns; sink rate
    [m/s] mean/p95/max over the touchdowns and the fraction of all n at most ``max_sink``;
    |along-track error| [m] mean/p95/max and the fraction of n within ``max_along``;
    |ground speed| [m/s] mean/max; |pitch| [deg] mean/max; fraction within all touchdown
    limits; number of runs that hit an actuator limit and the union of their names;
    mean touchdown time [s]; the final descent's mean duration [s] (to the touchdown)
    and how often each case of its sink reference flew the last cycle (``capture``,
    ``catch``, ``patience``, ...: :data:`airship_dt_control.synthesis.descent.BRANCHES`);
    per-cycle solve time p50/p99 [ms] over the runs' p50/p99 (the cycles before the
    final descent, which solves nothing)."""
    rows: list[dict[str, Any]] = []
    for k, rs in _by_controller(results).items():
        td = [r for r in rs if r.touchdown]
        n = len(rs)
        sink = [r.sink_rate for r in td]
        along = [abs(r.along_track_error) for r in td]
        names = sorted({name for r in rs for name in r.limits_hit})
        rows.append({
            "controller": k, "n": n, "failures": n - len(td), "touchdowns": len(td),
            "sink_mean": _stat(sink, "mean"), "sink_p95": _stat(sink, "p95"),
            "sink_max": _stat(sink, "max"),
            "frac_sink_ok": sum(1 for s in sink if s <= max_sink) / n if n else math.nan,
            "along_abs_mean": _stat(along, "mean"), "along_abs_p95": _stat(along, "p95"),
            "along_abs_max": _stat(along, "max"),
            "frac_along_ok": sum(1 for a in along if a <= max_along) / n if n else math.nan,
            "ground_speed_abs_mean": _stat([abs(r.ground_speed) for r in td], "mean"),
            "ground_speed_abs_max": _stat([abs(r.ground_speed) for r in td], "max"),
            "pitch_abs_mean": _stat([abs(math.degrees(r.pitch)) for r in td], "mean"),
            "pitch_abs_max": _stat([abs(math.degrees(r.pitch)) for r in td], "max"),
            "frac_within_limits": sum(1 for r in td if r.within_limits) / n if n else math.nan,
            "runs_limits_hit": sum(1 for r in rs if r.limits_hit),
            "limits_hit": " ".join(names) if names else "-",
            "touchdown_time_mean": _stat([r.time for r in td], "mean"),
            "final_descent_time_mean": _stat([r.final_descent_time for r in td], "mean"),
            "final_descent_ends": _counts(r.final_descent_end for r in td),
            "solve_ms_p50": _stat([r.solve_ms_p50 for r in rs], "mean"),
            "solve_ms_p99": _stat([r.solve_ms_p99 for r in rs], "max"),
        })
    return rows


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.3f}" if abs(v) < 1000 else f"{v:.1f}"
    return str(v)


def statistics_markdown(rows: Sequence[dict[str, Any]], title: str) -> str:
    """The statistics rows as a Markdown table (controllers as columns)."""
    names = [str(r["controller"]) for r in rows]
    out = [f"# {title}", "", "| figure | unit | " + " | ".join(names) + " |",
           "|---|---|" + "---|" * len(names)]
    for col, unit in STAT_COLUMNS[1:]:
        out.append(f"| {col} | {unit} | " + " | ".join(_fmt(r[col]) for r in rows) + " |")
    return "\n".join(out) + "\n"


def _run_row(r: RunResult) -> dict[str, Any]:
    row = dataclasses.asdict(r)
    row["pitch_deg"] = math.degrees(r.pitch) if math.isfinite(r.pitch) else math.nan
    row["violations"] = " ".join(r.violations)
    row["limits_hit"] = " ".join(r.limits_hit)
    return row


def plot_dispersion(results: Sequence[RunResult], path: Path, max_sink: float,
                    max_along: float, title: str) -> None:
    """PNG of touchdown along-track error [m] against sink rate [m/s], one colour per
    controller, with the limits drawn; failures are counted in the legend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5.0), dpi=120)
    for k, rs in _by_controller(results).items():
        td = [r for r in rs if r.touchdown]
        ax.scatter([r.along_track_error for r in td], [r.sink_rate for r in td], s=18,
                   alpha=0.75, label=f"{k} ({len(td)} touchdowns, {len(rs) - len(td)} "
                                     f"failures)")
    ax.axhline(max_sink, color="k", lw=0.8, ls="--")
    ax.axvline(-max_along, color="k", lw=0.8, ls=":")
    ax.axvline(max_along, color="k", lw=0.8, ls=":")
    ax.set_xlabel("along-track error of the CV at touchdown [m] (> 0 beyond the target)")
    ax.set_ylabel("sink rate of the lowest gear point [m/s]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_outputs(cfg: CampaignConfig, results: Sequence[RunResult],
                  scenario: Scenario) -> dict[str, Path]:
    """Write runs.csv, statistics.csv/.md, dispersion.png and campaign.json into
    cfg.output (created); returns their paths by name."""
    out = cfg.output
    out.mkdir(parents=True, exist_ok=True)
    tl = scenario.touchdown_limits
    rows = statistics(results, tl.max_sink_rate, tl.max_along_track_error)
    paths = {"runs": out / "runs.csv", "statistics_csv": out / "statistics.csv",
             "statistics_md": out / "statistics.md", "dispersion": out / "dispersion.png",
             "campaign": out / "campaign.json"}
    run_rows = [_run_row(r) for r in results]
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
    md = statistics_markdown(rows, title)
    md += (f"\nLimits: sink <= {tl.max_sink_rate:g} m/s, |along-track error| <= "
           f"{tl.max_along_track_error:g} m, |ground speed| <= {tl.max_ground_speed:g} m/s, "
           f"|pitch| <= {math.degrees(tl.max_pitch):g} deg. Fractions over all n runs "
           f"(failures count as outside); means, p95 and max over the touchdowns.\n")
    paths["statistics_md"].write_text(md, encoding="utf-8")
    plot_dispersion(results, paths["dispersion"], tl.max_sink_rate,
                    tl.max_along_track_error, title)
    meta = {"scenario": str(cfg.scenario_path), "scenario_name": scenario.name,
            "turbulence": cfg.turbulence, "gust_penetration": penetration,
            "seeds": list(cfg.seeds),
            "controllers": list(cfg.controllers), "integrator": cfg.integrator,
            "jobs": cfg.jobs}
    paths["campaign"].write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    return paths


# --- command line ---------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="landing_campaign",
        description="Monte Carlo landing campaign over turbulence seeds: statistics table "
                    "(CSV, Markdown) and touchdown dispersion plot per controller.")
    p.add_argument("--scenario", default=DEFAULT_SCENARIO,
                   help="scenario YAML file, or a name in msg_configs/scenarios/ "
                        f"(default {DEFAULT_SCENARIO})")
    p.add_argument("--turbulence", choices=TURBULENCE, default="light",
                   help="Dryden level replacing the scenario's (default light)")
    p.add_argument("--gust-penetration", choices=("point", "hull"), default=None,
                   help="how the turbulence meets the hull, replacing the scenario's: a "
                        "point gust (MODEL.md) or the hull mean of a frozen field")
    p.add_argument("--seeds", type=int, default=50, help="number of seeds (default 50)")
    p.add_argument("--first-seed", type=int, default=0,
                   help="wind seed of the first run (default 0); run k uses first + k")
    p.add_argument("--controllers", nargs="+", choices=CONTROLLERS, default=list(CONTROLLERS),
                   help="controllers to fly (default: dt baseline)")
    p.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                   help="parallel processes (default min(2, cores))")
    p.add_argument("--integrator", choices=INTEGRATORS, default="dt",
                   help="simulation integrator (default dt)")
    p.add_argument("--output", "-o", default=None,
                   help="output folder (default campaign_<scenario>_<turbulence>)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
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
    a = parser.parse_args(argv)
    if a.seeds < 1:
        parser.error(f"--seeds must be at least 1, got {a.seeds}")
    if a.first_seed < 0:
        parser.error(f"--first-seed must be at least 0, got {a.first_seed}")
    if a.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {a.jobs}")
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
                          gust_penetration=a.gust_penetration)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the campaign of the command line; prints the Markdown table and the paths."""
    cfg = parse_args(argv)
    scenario = load_scenario(cfg.scenario_path)
    t0 = time.perf_counter()
    results = run_campaign(cfg)
    paths = write_outputs(cfg, results, scenario)
    print(paths["statistics_md"].read_text(encoding="utf-8"))
    for name, p in paths.items():
        print(f"{name}: {p}")
    print(f"{len(results)} runs in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
