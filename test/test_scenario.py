"""Scenario YAML: the shipped files load; every kind of mistake is a clear ConfigError
and a non-zero exit from the command lines, with nothing written."""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from airship_sim import figures, scenario
from airship_sim.config import load_yaml_file
from airship_sim.errors import ConfigError
from airship_sim.scenario import default_scenario_path, load_scenario, scenario_dir

SHIPPED = sorted(scenario_dir().glob("*.yaml"))


@pytest.fixture(scope="module")
def raw() -> dict[str, Any]:
    return load_yaml_file(scenario_dir() / "turbulent_landing.yaml")


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_scenarios_load(path: Path) -> None:
    sc = load_scenario(path)
    assert sc.landing.landing_time <= sc.max_time
    assert sc.wind_config.mean_speed_mps >= 0.0


def test_default_landing_is_realistic() -> None:
    sc = load_scenario(default_scenario_path())
    assert 100.0 <= sc.initial.altitude <= 150.0
    assert 10.0 <= sc.initial.airspeed <= 15.0
    assert sc.wind.direction == "head" and 3.0 <= sc.wind.mean_speed <= 5.0
    assert 800.0 <= sc.landing.target_distance <= 1200.0
    gear_z = max(z for _, z in sc.vehicle.landing_gear.points)
    mean_sink = (sc.initial.altitude - gear_z) / sc.landing.landing_time
    assert 0.5 <= mean_sink <= 1.5
    assert sc.touchdown_limits.max_sink_rate == pytest.approx(0.5)
    assert sc.actuator_limits.side_swivel_max == pytest.approx(math.radians(120.0))


def test_turbulent_landing_sections(raw: dict[str, Any]) -> None:
    sc = load_scenario(scenario_dir() / "turbulent_landing.yaml")
    assert sc.wind_config.turbulence.w20_kt == 15.0
    assert len(sc.wind.gusts) == 1 and sc.wind.gusts[0].axis == "w"
    assert sc.ballast_drop is not None and sc.ballast_drop.trigger == "altitude"
    assert sc.ballast_drop.mass == 200.0 and sc.ballast_drop.tank == "main_tank"
    assert sc.landing.segment_boundaries == (60.0, 120.0, 160.0)
    # the turbulence meets the hull as a frozen field (airship_sim.wind): stations over
    # the whole hull, nose first, area-weighted
    st = sc.wind_config.turbulence.hull_stations
    assert sc.wind.gust_penetration == "hull" and len(st) == 48
    assert sum(c for _, c in st) == pytest.approx(1.0)
    d = [x for x, _ in st]
    assert d == sorted(d) and 0.0 < d[0] < 1.0 and sc.vehicle.hull.length - 1.0 < d[-1]
    mid = max(st, key=lambda s_: s_[1])[0]
    assert abs(mid - 0.5 * sc.vehicle.hull.length) < 1.0  # the widest section weighs most
    default = load_scenario(scenario_dir() / "default_landing.yaml")
    assert default.wind.gust_penetration == "point"
    assert default.wind_config.turbulence.hull_stations == ()


Edit = Callable[[dict[str, Any]], None]


def _set(path: str, value: Any) -> Edit:
    def edit(d: dict[str, Any]) -> None:
        keys = path.split(".")
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return edit


def _del(path: str) -> Edit:
    def edit(d: dict[str, Any]) -> None:
        keys = path.split(".")
        for k in keys[:-1]:
            d = d[k]
        del d[keys[-1]]
    return edit


def _cmd(start: float) -> dict[str, Any]:
    """An open-loop command entry (YAML form) starting at ``start`` s."""
    return {"start": {"value": start, "unit": "s"}, "side_swivel": {"value": 90, "unit": "deg"},
            "side_lever": {"value": 0.3, "unit": "1"}, "rear_swivel": {"value": 0, "unit": "deg"},
            "rear_lever": {"value": 0, "unit": "1"}, "elevator": {"value": 0, "unit": "deg"}}


MISTAKES: list[tuple[str, Edit, str, str]] = [
    ("missing key", _del("initial.altitude"), "initial.altitude", "missing key"),
    ("unknown key", _set("initial.colour", 1), "initial.colour", "unknown key"),
    ("unknown top key", _set("extra", 1), "extra", "unknown key"),
    ("wrong unit", _set("initial.altitude.unit", "s"), "initial.altitude.unit",
     "expected a unit of m"),
    ("out of range", _set("initial.altitude.value", -5), "initial.altitude.value",
     "expected a value"),
    ("not a number", _set("initial.airspeed.value", "fast"), "initial.airspeed.value",
     "finite number"),
    ("bad choice", _set("wind.turbulence", "violent"), "wind.turbulence", "expected one of"),
    ("bad direction", _set("wind.direction", "cross"), "wind.direction", "expected one of"),
    ("bad penetration", _set("wind.gust_penetration", "hul"), "wind.gust_penetration",
     "expected one of"),
    ("bad gust axis", _set("wind.gusts", [{"start": {"value": 1, "unit": "s"},
                                           "ramp": {"value": 1, "unit": "s"},
                                           "amplitude": {"value": 1, "unit": "m/s"},
                                           "axis": "v"}]), "wind.gusts[0].axis",
     "expected one of"),
    ("gusts not a list", _set("wind.gusts", 3), "wind.gusts", "list of gusts"),
    ("bad boundaries", _set("landing.segment_boundaries", {"value": [100, 50], "unit": "s"}),
     "landing.segment_boundaries.value[1]", "increasing"),
    ("boundary after T", _set("landing.segment_boundaries", {"value": [500], "unit": "s"}),
     "landing.segment_boundaries.value[0]", "inside"),
    ("swivel beyond vehicle", _set("actuator_limits.side_swivel_max.value", 150),
     "actuator_limits.side_swivel_max", "within the vehicle"),
    ("rate beyond vehicle", _set("actuator_limits.swivel_rate.value", 10),
     "actuator_limits.swivel_rate", "at most"),
    ("elevator beyond vehicle", _set("actuator_limits.elevator.value", 30),
     "actuator_limits.elevator", "at most"),
    ("ballast too heavy", _set("ballast_drop.mass.value", 900), "ballast_drop.mass.value",
     "at most"),
    ("bad tank", _set("ballast_drop.tank", "bucket"), "ballast_drop.tank", "expected one of"),
    ("bad trigger", _set("ballast_drop.trigger", "whim"), "ballast_drop.trigger",
     "expected one of"),
    ("drop above start", _set("ballast_drop.altitude.value", 500),
     "ballast_drop.altitude.value", "below the start"),
    ("control rate", _set("control_rate_hz", 0), "control_rate_hz", "integer"),
    ("max_time below T", _set("max_time.value", 10), "max_time.value", "at least"),
    ("missing vehicle", _set("vehicle", "nowhere.yaml"), "vehicle", "does not load"),
    ("schedule starts late", _set("open_loop", [_cmd(5.0)]), "open_loop[0].start.value",
     "start at 0"),
    ("schedule not increasing", _set("open_loop", [_cmd(0.0), _cmd(0.0)]),
     "open_loop[1].start.value", "start after"),
    ("schedule past max_time", _set("open_loop", [_cmd(0.0), _cmd(5000.0)]),
     "open_loop[1].start.value", "before max_time"),
    ("schedule entry", _set("open_loop", [3]), "open_loop[0]", "expected a mapping"),
    ("schedule empty", _set("open_loop", []), "open_loop", "non-empty"),
    ("single command late", _set("open_loop", _cmd(5.0)), "open_loop.start.value", "0 s"),
]


@pytest.mark.parametrize(("what", "edit", "key", "expected"), MISTAKES,
                         ids=[m[0] for m in MISTAKES])
def test_every_mistake_names_file_key_and_expectation(
        tmp_path: Path, raw: dict[str, Any], what: str, edit: Edit, key: str,
        expected: str, capsys: pytest.CaptureFixture[str]) -> None:
    data = copy.deepcopy(raw)
    edit(data)
    sub = tmp_path / "scenarios"
    sub.mkdir()
    (tmp_path / "zeppelin_nt.yaml").write_text(
        (scenario_dir().parent / "zeppelin_nt.yaml").read_text(encoding="utf-8"),
        encoding="utf-8")
    path = sub / "bad.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    err = info.value
    assert err.file == str(path) and err.key == key, str(err)
    assert expected in err.expected, str(err)
    # the command lines: exit code 2, the message, no traceback, nothing written
    assert scenario.main([str(path)]) == 2
    out = tmp_path / "figs"
    assert figures.main(["open-loop", "--out", str(out), "--scenario", str(path)]) == 2
    captured = capsys.readouterr()
    assert str(path) in captured.err and "Traceback" not in captured.err
    assert not out.exists()


def test_unreadable_and_non_mapping_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_scenario(tmp_path / "absent.yaml")
    bad = tmp_path / "list.yaml"
    bad.write_text("- 1\n- 2\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="mapping at the top level"):
        load_scenario(bad)
    broken = tmp_path / "broken.yaml"
    broken.write_text("a: [1, 2\n", encoding="utf-8")
    assert scenario.main([str(broken)]) == 2


def test_open_loop_figure_needs_an_open_loop_section(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = scenario_dir() / "turbulent_landing.yaml"
    assert load_scenario(path).open_loop is None
    out = tmp_path / "figs"
    assert figures.main(["open-loop", "--out", str(out), "--scenario", str(path)]) == 2
    captured = capsys.readouterr()
    assert "open_loop" in captured.err and str(path) in captured.err
    assert "Traceback" not in captured.err and not out.exists()


def test_open_loop_schedule_loads() -> None:
    sc = load_scenario(scenario_dir() / "landing_segments_600s.yaml")
    starts = [c.start for c in sc.open_loop_schedule]
    assert starts == [0.0, 150.0, 300.0, 450.0] and sc.open_loop == sc.open_loop_schedule[0]
    assert sc.open_loop_at(149.0) == sc.open_loop_schedule[0]
    assert sc.open_loop_at(150.0) == sc.open_loop_schedule[1]
    assert sc.open_loop_at(599.0) == sc.open_loop_schedule[3]
    single = load_scenario(scenario_dir() / "open_loop_mu0.yaml")
    assert single.open_loop_schedule == (single.open_loop,)
    assert load_scenario(scenario_dir() / "turbulent_landing.yaml").open_loop_at(1.0) is None


def test_open_loop_figure_is_written(tmp_path: Path) -> None:
    assert figures.main(["open-loop", "--out", str(tmp_path)]) == 0
    png = tmp_path / "open_loop_altitude_distance.png"
    assert png.stat().st_size > 10_000
    mu0, mu90 = figures.open_loop_variants()
    # both are landing-like descents: they end on the ground (CV at gear height),
    # mu = 0 beyond the set distance, mu = 90 deg short of it, never far above the start
    for tr in (mu0, mu90):
        assert tr.altitude[-1] < 12.0 and tr.altitude.max() < 150.0
    assert mu0.distance[-1] > 1000.0 > mu90.distance[-1] > 0.0
