"""The Monte Carlo campaign command (airship_dt_control.campaign): bad arguments, and a
small baseline campaign whose table and plot agree with the individual runs."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from airship_dt_control import campaign
from airship_dt_control.campaign import RunResult, run_one, statistics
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


def test_statistics_of_hand_made_results() -> None:
    rs = [RunResult("b", 0, "touchdown", True, sink_rate=0.2, along_track_error=-1.0,
                    ground_speed=0.1, pitch=math.radians(1.0), within_limits=True,
                    final_descent_time=30.0, final_descent_end="capture"),
          RunResult("b", 1, "touchdown", True, sink_rate=0.8, along_track_error=7.0,
                    ground_speed=-0.3, pitch=math.radians(-2.0), within_limits=False,
                    limits_hit=("thrust_at_limit",), final_descent_time=50.0,
                    final_descent_end="patience"),
          RunResult("b", 3, "touchdown", True, sink_rate=0.1, along_track_error=0.0,
                    within_limits=True, final_descent_end="capture"),
          RunResult("b", 2, "time_limit", False, final_descent_end="wait")]
    (row,) = statistics(rs, 0.5, 5.0)
    assert (row["n"], row["failures"], row["touchdowns"]) == (4, 1, 3)
    assert row["sink_mean"] == pytest.approx(1.1 / 3) and row["sink_max"] == pytest.approx(0.8)
    assert row["frac_sink_ok"] == pytest.approx(2 / 4)
    assert row["along_abs_mean"] == pytest.approx(8.0 / 3)
    assert row["frac_along_ok"] == pytest.approx(2 / 4)
    assert row["pitch_abs_max"] == pytest.approx(2.0)
    assert row["runs_limits_hit"] == 1 and row["limits_hit"] == "thrust_at_limit"
    assert row["frac_within_limits"] == pytest.approx(2 / 4)
    # the final descent over the touchdowns: mean of the known durations, the endings
    assert row["final_descent_time_mean"] == pytest.approx(40.0)
    assert row["final_descent_ends"] == "capture 2 patience 1"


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
                 "campaign.json"):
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
