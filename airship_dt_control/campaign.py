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
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from airship_sim.control import SolveStatus
from airship_sim.errors import ConfigError
from airship_sim.scenario import Scenario, load_scenario, scenario_dir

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
    cycle_ms_p50: float = math.nan
    cycle_ms_p99: float = math.nan
    #: cycles whose report has a solve status other than NONE, and those CONVERGED
    solves: int = 0
    converged: int = 0
    wall_time: float = math.nan
    error: str = ""
    #: every cycle's controller time [ms] (not written to runs.csv; pooled by statistics)
    cycle_ms: tuple[float, ...] = ()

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


# --- statistics -----------------------------------------------------------------------------

#: z of a two-sided 95 % interval
Z95 = 1.959963984540054

#: The statistics columns, in order (name, unit). ``frac_*`` are fractions of all n runs,
#: ``*_lo``/``*_hi`` their 95 % Wilson interval; the other figures are over the touchdowns
#: (the cycle times over every cycle of every run, the converged fraction over the solves).
STAT_COLUMNS: tuple[tuple[str, str], ...] = (
    ("controller", ""), ("n", ""), ("failures", ""), ("touchdowns", ""),
    ("within_limits", ""), ("frac_within_limits", "1"), ("frac_within_limits_lo", "1"),
    ("frac_within_limits_hi", "1"),
    ("sink_ok", ""), ("frac_sink_ok", "1"), ("frac_sink_ok_lo", "1"), ("frac_sink_ok_hi", "1"),
    ("along_ok", ""), ("frac_along_ok", "1"), ("frac_along_ok_lo", "1"),
    ("frac_along_ok_hi", "1"),
    ("sink_mean", "m/s"), ("sink_p95", "m/s"), ("sink_max", "m/s"),
    ("along_abs_mean", "m"), ("along_abs_p95", "m"), ("along_abs_max", "m"),
    ("ground_speed_abs_mean", "m/s"), ("ground_speed_abs_p95", "m/s"),
    ("ground_speed_abs_max", "m/s"),
    ("pitch_abs_mean", "deg"), ("pitch_abs_p95", "deg"), ("pitch_abs_max", "deg"),
    ("touchdown_time_mean", "s"), ("touchdown_time_p95", "s"),
    ("cycle_ms_p50", "ms"), ("cycle_ms_p99", "ms"),
    ("solves", ""), ("frac_converged", "1"),
    ("runs_limits_hit", ""), ("limits_hit", ""), ("wall_time_mean", "s"),
)


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a proportion: k successes in n trials, at the normal
    quantile z (default the two-sided 95 %); (nan, nan) for n = 0."""
    if n <= 0:
        return math.nan, math.nan
    if not 0 <= k <= n:
        raise ValueError(f"wilson_interval: need 0 <= k <= n, got k={k}, n={n}")
    p = k / n
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    lo = 0.0 if k == 0 else max(0.0, centre - half)       # exact at the ends
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


def _stat(values: Iterable[float], how: str) -> float:
    v = np.asarray([x for x in values if math.isfinite(x)], dtype=float)
    if v.size == 0:
        return math.nan
    if how == "mean":
        return float(np.mean(v))
    if how == "max":
        return float(np.max(v))
    if how == "p50":
        return float(np.percentile(v, 50))
    if how == "p99":
        return float(np.percentile(v, 99))
    return float(np.percentile(v, 95))


def _by_controller(results: Sequence[RunResult]) -> dict[str, list[RunResult]]:
    """The runs of each controller, controllers in order of appearance."""
    out: dict[str, list[RunResult]] = {}
    for r in results:
        out.setdefault(r.controller, []).append(r)
    return out


def _fraction(row: dict[str, Any], name: str, k: int, n: int) -> None:
    lo, hi = wilson_interval(k, n)
    row[name] = k / n if n else math.nan
    row[f"{name}_lo"], row[f"{name}_hi"] = lo, hi


def statistics(results: Sequence[RunResult], max_sink: float,
               max_along: float) -> list[dict[str, Any]]:
    """One row per controller (in order of appearance), :data:`STAT_COLUMNS`: n,
    failures, touchdowns; the runs within all touchdown limits, with a sink rate at most
    ``max_sink`` [m/s] and with |along-track error| at most ``max_along`` [m], each as a
    count, a fraction of all n and its 95 % Wilson interval; sink rate [m/s],
    |along-track error| [m], |ground speed| [m/s] and |pitch| [deg] mean/p95/max over the
    touchdowns; touchdown time [s] mean/p95; controller time per cycle [ms] p50/p99 over
    every cycle of every run (pooled); the solves and the fraction CONVERGED (NaN without
    a solve status); the runs that hit an actuator limit and the union of their names;
    the mean wall time of a run [s]."""
    rows: list[dict[str, Any]] = []
    for k, rs in _by_controller(results).items():
        td = [r for r in rs if r.touchdown]
        n = len(rs)
        sink = [r.sink_rate for r in td]
        along = [abs(r.along_track_error) for r in td]
        gs = [abs(r.ground_speed) for r in td]
        pitch = [abs(math.degrees(r.pitch)) for r in td]
        names = sorted({name for r in rs for name in r.limits_hit})
        ms = [v for r in rs for v in r.cycle_ms]
        if not ms:      # results read back from runs.csv: no per-cycle times
            ms50 = _stat([r.cycle_ms_p50 for r in rs], "p50")
            ms99 = _stat([r.cycle_ms_p99 for r in rs], "max")
        else:
            ms50, ms99 = _stat(ms, "p50"), _stat(ms, "p99")
        solves = sum(r.solves for r in rs)
        row: dict[str, Any] = {"controller": k, "n": n, "failures": n - len(td),
                               "touchdowns": len(td)}
        for name, count in (("within_limits", sum(1 for r in td if r.within_limits)),
                            ("sink_ok", sum(1 for s in sink if s <= max_sink)),
                            ("along_ok", sum(1 for a in along if a <= max_along))):
            row[name] = count
            _fraction(row, f"frac_{name}", count, n)
        row.update({
            "sink_mean": _stat(sink, "mean"), "sink_p95": _stat(sink, "p95"),
            "sink_max": _stat(sink, "max"),
            "along_abs_mean": _stat(along, "mean"), "along_abs_p95": _stat(along, "p95"),
            "along_abs_max": _stat(along, "max"),
            "ground_speed_abs_mean": _stat(gs, "mean"),
            "ground_speed_abs_p95": _stat(gs, "p95"), "ground_speed_abs_max": _stat(gs, "max"),
            "pitch_abs_mean": _stat(pitch, "mean"), "pitch_abs_p95": _stat(pitch, "p95"),
            "pitch_abs_max": _stat(pitch, "max"),
            "touchdown_time_mean": _stat([r.time for r in td], "mean"),
            "touchdown_time_p95": _stat([r.time for r in td], "p95"),
            "cycle_ms_p50": ms50, "cycle_ms_p99": ms99,
            "solves": solves,
            "frac_converged": (sum(r.converged for r in rs) / solves) if solves else math.nan,
            "runs_limits_hit": sum(1 for r in rs if r.limits_hit),
            "limits_hit": " ".join(names) if names else "-",
            "wall_time_mean": _stat([r.wall_time for r in rs], "mean"),
        })
        rows.append(row)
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
    del row["cycle_ms"]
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


def _json_safe(v: Any) -> Any:
    """NaN and infinities as None (JSON has neither)."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    return v


def campaign_label(meta: dict[str, Any]) -> str:
    """A campaign's column heading: scenario, turbulence (gust penetration), seeds."""
    seeds = list(meta.get("seeds") or [])
    if not seeds:
        span = "no seeds"
    elif len(seeds) == 1:
        span = f"seed {seeds[0]}"
    elif seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        span = f"seeds {seeds[0]}-{seeds[-1]}"
    else:
        span = f"{len(seeds)} seeds"
    turb = str(meta.get("turbulence", "?"))
    level = "calm" if turb == "none" else f"{turb} ({meta.get('gust_penetration', '?')})"
    return f"{meta.get('scenario_name', '?')}, {level}, {span}"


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
    paths["summary"].write_text(json.dumps(_json_safe(summary), indent=2) + "\n",
                                encoding="utf-8")
    return paths


# --- the table of several campaigns -----------------------------------------------------------


def _num(v: Any) -> float:
    return float(v) if isinstance(v, (int, float)) else math.nan


def _pct(row: dict[str, Any], name: str) -> str:
    """``"k / n, 96 % (86-99)"``: a fraction of the row with its Wilson interval."""
    n = int(row.get("n") or 0)
    if n == 0:
        return "-"
    frac, lo, hi = (_num(row.get(f"frac_{name}")), _num(row.get(f"frac_{name}_lo")),
                    _num(row.get(f"frac_{name}_hi")))
    return (f"{row.get(name, '?')} / {n}, {100 * frac:.0f} % "
            f"({100 * lo:.0f}-{100 * hi:.0f})")


def _pair(row: dict[str, Any], a: str, b: str, digits: int) -> str:
    x, y = _num(row.get(a)), _num(row.get(b))
    if math.isnan(x) and math.isnan(y):
        return "-"
    return f"{x:.{digits}f} / {y:.{digits}f}"


def _pair1(row: dict[str, Any], a: str) -> str:
    x = _num(row.get(a))
    return "-" if math.isnan(x) else f"{x:.1f}"


#: the rows of the campaign table: (label, how to print a statistics row); ``{sink}`` and
#: ``{along}`` in a label are the touchdown limits [m/s, m]
TABLE_ROWS: tuple[tuple[str, Any], ...] = (
    ("within all limits", lambda r: _pct(r, "within_limits")),
    ("sink ≤ {sink:g} m/s", lambda r: _pct(r, "sink_ok")),
    ("within {along:g} m", lambda r: _pct(r, "along_ok")),
    ("failures (no touchdown)", lambda r: str(r.get("failures", "-"))),
    ("sink mean / p95 [m/s]", lambda r: _pair(r, "sink_mean", "sink_p95", 2)),
    ("along-track abs mean / p95 [m]", lambda r: _pair(r, "along_abs_mean", "along_abs_p95", 1)),
    ("ground speed mean / p95 [m/s]",
     lambda r: _pair(r, "ground_speed_abs_mean", "ground_speed_abs_p95", 2)),
    ("pitch abs mean / p95 [deg]", lambda r: _pair(r, "pitch_abs_mean", "pitch_abs_p95", 2)),
    ("touchdown time mean / p95 [s]",
     lambda r: _pair(r, "touchdown_time_mean", "touchdown_time_p95", 1)),
    ("cycle p50 / p99 [ms]", lambda r: _pair(r, "cycle_ms_p50", "cycle_ms_p99", 2)),
    ("wall time of a run mean [s]", lambda r: _pair1(r, "wall_time_mean")),
    ("solver converged", lambda r: "-" if not r.get("solves") else
     f"{100 * _num(r.get('frac_converged')):.1f} % of {r['solves']}"),
)


#: the labels with a limit in them, for campaigns whose limits differ
_UNLIMITED_LABELS = {"sink ≤ {sink:g} m/s": "sink within its limit",
                     "within {along:g} m": "within the along-track limit"}


def load_summary(path: str | Path) -> dict[str, Any]:
    """A campaign's summary.json; ValueError naming the file when it is not one."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise ValueError(f"{p}: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("statistics"), list):
        raise ValueError(f"{p}: not a campaign summary (no 'statistics' list)")
    return data


def campaign_table(summaries: Sequence[dict[str, Any]],
                   sources: Sequence[str] = ()) -> str:
    """The Markdown table of several campaigns: one column per summary (in order), for each
    controller the rows of :data:`TABLE_ROWS` (fractions as k / n, percent and the 95 %
    Wilson interval in brackets; means and p95 over the touchdowns), then the limits and
    each campaign's command. ``sources``: the summary files named in the footer."""
    labels = [campaign_label(s) for s in summaries]
    controllers: list[str] = []
    for s in summaries:
        for row in s["statistics"]:
            if row["controller"] not in controllers:
                controllers.append(str(row["controller"]))
    lines = ["| | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    limits = {json.dumps(s.get("limits"), sort_keys=True) for s in summaries}
    lim0 = (summaries[0].get("limits") or {}) if summaries else {}
    same = len(limits) == 1 and bool(lim0)
    for ctl in controllers:
        rows = [next((r for r in s["statistics"] if r["controller"] == ctl), None)
                for s in summaries]
        for label, show in TABLE_ROWS:
            cells = ["-" if r is None else show(r) for r in rows]
            if label == "solver converged" and all(c == "-" for c in cells):
                continue
            if "{" in label:
                label = (label.format(sink=lim0["max_sink_rate_mps"],
                                      along=lim0["max_along_track_error_m"]) if same
                         else _UNLIMITED_LABELS.get(label, label))
            lines.append(f"| {ctl}: {label} | " + " | ".join(cells) + " |")
    notes = [""]
    if same:
        lim = lim0
        notes.append(f"Touchdown limits: sink ≤ {lim['max_sink_rate_mps']:g} m/s, "
                     f"|along-track error| ≤ {lim['max_along_track_error_m']:g} m, "
                     f"|ground speed| ≤ {lim['max_ground_speed_mps']:g} m/s, |pitch| ≤ "
                     f"{lim['max_pitch_deg']:g} deg. Fractions over all runs (a run "
                     f"without touchdown counts as outside), 95 % Wilson interval in "
                     f"brackets; means and p95 over the touchdowns; cycle times over "
                     f"every cycle (wall time of the controller call).")
    notes.append("")
    notes.append("Commands:")
    notes.append("")
    for label, s in zip(labels, summaries, strict=True):
        cmd = " ".join(str(a) for a in s.get("command") or ["?"])
        notes.append(f"- {label}: `{cmd}`")
    if sources:
        notes.append("")
        notes.append(f"Generated by `landing_campaign --table {' '.join(sources)}`.")
    return "\n".join(lines + notes) + "\n"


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
