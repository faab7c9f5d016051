"""Statistics of landing campaigns: one landing's record (:class:`RunResult`), the
statistics per controller (fractions with their 95 % Wilson intervals, means, p95 and
maxima of the touchdown figures, cycle times, the solver's converged fraction), their
markdown and the touchdown-dispersion plot, and the table of several campaigns built
from their ``summary.json`` files."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "STAT_COLUMNS",
    "RunResult",
    "campaign_label",
    "campaign_table",
    "json_safe",
    "load_summary",
    "plot_dispersion",
    "run_row",
    "statistics",
    "statistics_markdown",
    "wilson_interval",
]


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


def run_row(r: RunResult) -> dict[str, Any]:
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


def json_safe(v: Any) -> Any:
    """NaN and infinities as None (JSON has neither)."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [json_safe(x) for x in v]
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
