"""The Monte Carlo campaign command (airship_dt_control.campaign): bad arguments, the
statistics, Wilson intervals and the table of several campaigns on hand-made results, and a
small baseline campaign whose table and plot agree with the individual runs."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import replace as dataclasses_replace
from pathlib import Path

import numpy as np
import pytest

from airship_dt_control import campaign
from airship_dt_control.campaign import (
    RunResult,
    campaign_table,
    run_one,
    statistics,
    wilson_interval,
)
from airship_sim.scenario import load_scenario


@pytest.mark.parametrize("argv, message", [
    (["--seeds", "0"], "--seeds must be at least 1"),
    (["--jobs", "0"], "--jobs must be at least 1"),
    (["--first-seed", "-3"], "--first-seed must be at least 0"),
    (["--controllers", "pid"], "invalid choice: 'pid'"),
    (["--turbulence", "extreme"], "invalid choice: 'extreme'"),
    (["--gust-penetration", "wing"], "invalid choice: 'wing'"),
    (["--scenario", "no_such_scenario"], "no scenario file"),
    (["--seeds", "many"], "invalid int value"),
    (["--run-timeout", "0"], "--run-timeout must be positive"),
])
def test_bad_arguments_exit_2_and_write_nothing(tmp_path: Path, argv: list[str], message: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as exc:
        campaign.main([*argv, "--output", str(out)])
    assert exc.value.code == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_broken_scenario_and_output_file(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\n", encoding="utf-8")
    with pytest.raises(SystemExit) as exc:
        campaign.main(["--scenario", str(bad), "--output", str(tmp_path / "o")])
    assert exc.value.code == 2 and "--scenario" in capsys.readouterr().err
    target = tmp_path / "a_file"
    target.write_text("", encoding="utf-8")
    with pytest.raises(SystemExit) as exc:
        campaign.main(["--output", str(target)])
    assert exc.value.code == 2 and "not a folder" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_gust_penetration_replaces_the_scenarios() -> None:
    cfg = campaign.parse_args(["--gust-penetration", "point", "--seeds", "1"])
    assert cfg.gust_penetration == "point"
    base = load_scenario(cfg.scenario_path)
    assert base.wind.gust_penetration == "hull"  # the turbulent landing's own
    point = campaign.campaign_scenario(base, 4, "light", cfg.gust_penetration)
    assert point.wind_config.turbulence.hull_stations == ()
    kept = campaign.campaign_scenario(base, 4, "light")
    assert len(kept.wind_config.turbulence.hull_stations) == 48
    assert campaign.parse_args(["--seeds", "1"]).gust_penetration is None


def _hand_made() -> list[RunResult]:
    return [RunResult("b", 0, "touchdown", True, time=100.0, sink_rate=0.2,
                      along_track_error=-1.0, ground_speed=0.1, pitch=math.radians(1.0),
                      within_limits=True, cycle_ms=(1.0, 2.0, 3.0), solves=3, converged=3),
            RunResult("b", 1, "touchdown", True, time=200.0, sink_rate=0.8,
                      along_track_error=7.0, ground_speed=-0.3, pitch=math.radians(-2.0),
                      within_limits=False, limits_hit=("thrust_at_limit",),
                      cycle_ms=(4.0,), solves=2, converged=1),
            RunResult("b", 3, "touchdown", True, time=150.0, sink_rate=0.1,
                      along_track_error=0.0, ground_speed=0.0, pitch=0.0, within_limits=True),
            RunResult("b", 2, "time_limit", False)]


def test_statistics_of_hand_made_results() -> None:
    (row,) = statistics(_hand_made(), 0.5, 5.0)
    assert (row["n"], row["failures"], row["touchdowns"]) == (4, 1, 3)
    assert row["sink_mean"] == pytest.approx(1.1 / 3) and row["sink_max"] == pytest.approx(0.8)
    assert row["sink_p95"] == pytest.approx(np.percentile([0.2, 0.8, 0.1], 95))
    assert (row["sink_ok"], row["frac_sink_ok"]) == (2, pytest.approx(2 / 4))
    assert row["along_abs_mean"] == pytest.approx(8.0 / 3)
    assert (row["along_ok"], row["frac_along_ok"]) == (2, pytest.approx(2 / 4))
    assert row["ground_speed_abs_p95"] == pytest.approx(np.percentile([0.1, 0.3, 0.0], 95))
    assert row["pitch_abs_max"] == pytest.approx(2.0)
    assert row["touchdown_time_mean"] == pytest.approx(150.0)
    assert row["runs_limits_hit"] == 1 and row["limits_hit"] == "thrust_at_limit"
    assert (row["within_limits"], row["frac_within_limits"]) == (2, pytest.approx(2 / 4))
    lo, hi = wilson_interval(2, 4)
    assert (row["frac_within_limits_lo"], row["frac_within_limits_hi"]) == (lo, hi)
    # cycle times pooled over every cycle of every run; converged over the solves
    assert row["cycle_ms_p50"] == pytest.approx(2.5)
    assert row["cycle_ms_p99"] == pytest.approx(np.percentile([1, 2, 3, 4], 99))
    assert (row["solves"], row["frac_converged"]) == (5, pytest.approx(4 / 5))
    assert not any("final_descent" in k for k in row)


def test_no_solve_status_gives_no_converged_fraction() -> None:
    (row,) = statistics([RunResult("b", 0, "touchdown", True, sink_rate=0.1,
                                   along_track_error=0.0, within_limits=True)], 0.5, 5.0)
    assert row["solves"] == 0 and math.isnan(row["frac_converged"])


@pytest.mark.parametrize("k, n, lo, hi", [
    # Wilson score intervals at z = 1.96 (Newcombe 1998, Table I, and by hand)
    (81, 263, 0.2553, 0.3662),
    (15, 148, 0.0624, 0.1605),
    (0, 20, 0.0, 0.1611),
    (20, 20, 0.8389, 1.0),
    (1, 1, 0.2065, 1.0),
])
def test_wilson_interval(k: int, n: int, lo: float, hi: float) -> None:
    a, b = wilson_interval(k, n)
    assert a == pytest.approx(lo, abs=1e-4) and b == pytest.approx(hi, abs=1e-4)


def test_wilson_interval_bounds_and_edges() -> None:
    for n in (1, 7, 50, 100):
        for k in range(n + 1):
            lo, hi = wilson_interval(k, n)
            assert 0.0 <= lo <= k / n <= hi <= 1.0
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    with pytest.raises(ValueError):
        wilson_interval(5, 4)
    # wider at 99 % than at 95 %
    assert wilson_interval(10, 50, z=2.576)[0] < wilson_interval(10, 50)[0]


def _summary(name: str, turbulence: str, seeds: list[int], rows: list[dict[str, object]],
             penetration: str = "hull") -> dict[str, object]:
    return {"name": name, "scenario_name": "turbulent_landing", "turbulence": turbulence,
            "gust_penetration": penetration, "seeds": seeds,
            "command": ["landing_campaign", "--turbulence", turbulence, "--seeds",
                        str(len(seeds))],
            "limits": {"max_sink_rate_mps": 0.5, "max_along_track_error_m": 5.0,
                       "max_ground_speed_mps": 1.0, "max_pitch_deg": 5.0},
            "statistics": json.loads(json.dumps(rows, default=str).replace("NaN", "null"))}


def test_table_of_several_campaigns(tmp_path: Path) -> None:
    dt_rows = statistics([dataclasses_replace(r, controller="dt") for r in _hand_made()],
                         0.5, 5.0)
    base_rows = statistics(_hand_made(), 0.5, 5.0)
    light = _summary("light", "light", list(range(100)), dt_rows + base_rows)
    calm = _summary("calm", "none", [0], base_rows)
    text = campaign_table([calm, light], sources=["c/summary.json", "l/summary.json"])
    lines = text.splitlines()
    assert lines[0] == ("| | turbulent_landing, calm, seed 0 | "
                        "turbulent_landing, light (hull), seeds 0-99 |")
    lo, hi = wilson_interval(2, 4)
    cell = f"2 / 4, 50 % ({100 * lo:.0f}-{100 * hi:.0f})"
    row = next(ln for ln in lines if ln.startswith("| dt: within all limits |"))
    assert row == f"| dt: within all limits | - | {cell} |"   # calm has no dt column
    assert f"| b: sink ≤ 0.5 m/s | {cell} | {cell} |" in lines
    assert f"| b: within 5 m | {cell} | {cell} |" in lines
    assert any(ln.startswith("| b: sink mean / p95 [m/s] | 0.37 / ") for ln in lines)
    assert "| b: solver converged | 80.0 % of 5 | 80.0 % of 5 |" in lines
    assert "| b: cycle p50 / p99 [ms] | 2.50 / 3.97 | 2.50 / 3.97 |" in lines
    assert not any("final descent" in ln.lower() for ln in lines)
    assert "`landing_campaign --turbulence light --seeds 100`" in text
    assert "Generated by `landing_campaign --table c/summary.json l/summary.json`." in text
    # the command line: files in, Markdown out
    files = []
    for s in (calm, light):
        f = tmp_path / str(s["name"]) / "summary.json"
        f.parent.mkdir()
        f.write_text(json.dumps(s), encoding="utf-8")
        files.append(str(f))
    out = tmp_path / "table.md"
    assert campaign.main(["--table", *files, "--table-output", str(out)]) == 0
    assert out.read_text(encoding="utf-8").splitlines()[:len(lines) - 3] == lines[:-3]


def test_table_without_solve_status_has_no_converged_row() -> None:
    rows = statistics([RunResult("dt", 0, "touchdown", True, sink_rate=0.1,
                                 along_track_error=0.0, within_limits=True)], 0.5, 5.0)
    text = campaign_table([_summary("x", "light", [0, 1], rows)])
    assert "solver converged" not in text
    assert "| dt: within all limits | 1 / 1, 100 % (21-100) |" in text


def test_table_of_a_file_that_is_not_a_summary(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "summary.json"
    bad.write_text("[]", encoding="utf-8")
    assert campaign.main(["--table", str(bad)]) == 2
    assert "not a campaign summary" in capsys.readouterr().err


def test_run_over_its_timeout_is_a_failure() -> None:
    r = run_one("baseline", str(campaign._resolve_scenario("short_landing")), 0, "light",
                timeout=1e-3)
    assert (r.outcome, r.touchdown) == ("timeout", False)
    assert "RunTimeoutError" in r.error


def test_small_baseline_campaign_writes_table_and_plot(tmp_path: Path,
                                                       capsys: pytest.CaptureFixture[str]
                                                       ) -> None:
    out = tmp_path / "camp"
    code = campaign.main(["--controllers", "baseline", "--seeds", "2", "--first-seed", "3",
                          "--jobs", "1", "--no-progress", "--output", str(out)])
    assert code == 0
    printed = capsys.readouterr().out
    assert "| sink_p95 |" in printed
    for name in ("runs.csv", "statistics.csv", "statistics.md", "dispersion.png",
                 "campaign.json", "summary.json"):
        assert (out / name).is_file(), name
    assert (out / "dispersion.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with (out / "runs.csv").open(encoding="utf-8") as fh:
        runs = list(csv.DictReader(fh))
    assert [(r["controller"], int(r["seed"])) for r in runs] == [("baseline", 3),
                                                                  ("baseline", 4)]
    with (out / "statistics.csv").open(encoding="utf-8") as fh:
        (stats,) = list(csv.DictReader(fh))
    # the table agrees with the individual runs, and a run is reproducible by its seed
    scenario = str(campaign._resolve_scenario(campaign.DEFAULT_SCENARIO))
    again = [run_one("baseline", scenario, s, "light") for s in (3, 4)]
    for row, r in zip(runs, again, strict=True):
        assert row["outcome"] == r.outcome
        if r.touchdown:
            assert float(row["sink_rate"]) == pytest.approx(r.sink_rate, rel=1e-12)
            assert float(row["along_track_error"]) == pytest.approx(r.along_track_error,
                                                                    rel=1e-12)
    td = [r for r in again if r.touchdown]
    assert int(stats["n"]) == 2 and int(stats["failures"]) == 2 - len(td)
    if td:
        sink = np.array([r.sink_rate for r in td])
        along = np.abs([r.along_track_error for r in td])
        assert float(stats["sink_max"]) == pytest.approx(sink.max(), rel=1e-9)
        assert float(stats["sink_mean"]) == pytest.approx(sink.mean(), rel=1e-9)
        assert float(stats["along_abs_max"]) == pytest.approx(along.max(), rel=1e-9)
        assert float(stats["frac_sink_ok"]) == pytest.approx(np.sum(sink <= 0.5) / 2)
        assert float(stats["frac_along_ok"]) == pytest.approx(np.sum(along <= 5.0) / 2)
    md = (out / "statistics.md").read_text(encoding="utf-8")
    assert "turbulence light" in md and "| baseline |" in md
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["seeds"] == [3, 4] and summary["command"][0] == "landing_campaign"
    assert "--first-seed" in summary["command"]
    assert summary["statistics"][0]["n"] == 2
    assert summary["limits"]["max_pitch_deg"] == pytest.approx(5.0)


def test_parallel_runs_match_serial(tmp_path: Path) -> None:
    cfg = campaign.parse_args(["--controllers", "baseline", "--seeds", "2", "--jobs", "2",
                               "--scenario", "short_landing", "--no-progress",
                               "--output", str(tmp_path / "p")])
    par = campaign.run_campaign(cfg)
    ser = [run_one("baseline", str(cfg.scenario_path), s, "light") for s in cfg.seeds]
    assert [r.seed for r in par] == [0, 1]
    for a, b in zip(par, ser, strict=True):
        assert a.outcome == b.outcome
        assert (a.sink_rate == b.sink_rate) or (math.isnan(a.sink_rate)
                                                and math.isnan(b.sink_rate))
