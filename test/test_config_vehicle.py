"""The vehicle YAML and the generic loader: SI conversion and every kind of mistake."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import yaml

from airship_sim.config import (
    UNITS,
    build_dataclass,
    integer,
    load_dataclass,
    load_yaml_file,
    quantity,
    to_si,
)
from airship_sim.errors import ConfigError
from airship_sim.vehicle import default_vehicle_path, load_vehicle


@pytest.fixture(scope="module")
def raw() -> dict[str, Any]:
    return load_yaml_file(default_vehicle_path())


def _write(tmp_path: Path, data: dict[str, Any]) -> Path:
    path = tmp_path / "vehicle.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def _error(tmp_path: Path, raw: dict[str, Any], edit: Any) -> ConfigError:
    data = copy.deepcopy(raw)
    edit(data)
    path = _write(tmp_path, data)
    with pytest.raises(ConfigError) as info:
        load_vehicle(path)
    assert str(path) in str(info.value)
    assert info.value.file == str(path)
    return info.value


def test_default_vehicle_loads_in_si() -> None:
    v = load_vehicle()
    assert v.hull.length == 75.1
    assert v.hull.envelope_volume == 8225.0
    assert v.mass.total_mass == 10376.0
    assert v.mass.cg == (0.0, 4.0)
    assert v.fins.elevator_limit == pytest.approx(math.radians(20.0))
    assert v.propulsion.side_swivel_max == pytest.approx(math.radians(120.0))
    assert v.propulsion.swivel_rate_limit == pytest.approx(math.radians(5.0))
    assert v.propulsion.engine_power == pytest.approx(147e3)
    assert v.propulsion.max_thrust_per_engine.x == (0.0, 10.0, 20.0, 30.0, 36.0)
    assert v.propulsion.max_thrust_per_engine.y[0] == pytest.approx(3600.0)
    assert v.landing_gear.points == ((14.15, 10.45), (-24.85, 7.65))
    assert v.ballast.main_tank.mass == 700.0


def test_unit_table_conversions() -> None:
    assert to_si(126.0, "km/h") == pytest.approx(35.0)
    assert to_si(15.0, "kt") == pytest.approx(7.716667, rel=1e-6)
    assert to_si(200.0, "hp") == pytest.approx(149.14e3, rel=1e-4)
    assert to_si(3.6, "kN") == 3600.0
    assert to_si(180.0, "deg") == pytest.approx(math.pi)
    assert UNITS["deg/s"][0] == "rad/s"


def test_missing_key(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"].pop("length"))
    assert err.key == "hull.length"
    assert "missing key" in str(err)


def test_missing_section(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d.pop("fins"))
    assert err.key == "fins" and "missing key" in str(err)


def test_unknown_key(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"].update(colour="white"))
    assert err.key == "hull.colour"
    assert "unknown key" in str(err) and "length" in str(err)


def test_unknown_key_inside_a_quantity(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["mass"]["total_mass"].update(units="kg"))
    assert err.key == "mass.total_mass.units"
    assert "expected one of value, unit, source, note" in str(err)


def test_wrong_unit(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"]["length"].update(unit="kg"))
    assert err.key == "hull.length.unit"
    assert "expected a unit of m (one of m, km, ft)" in str(err) and "'kg'" in str(err)


def test_unknown_unit(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["fins"]["elevator_limit"].update(unit="grad"))
    assert err.key == "fins.elevator_limit.unit"
    assert "unit of rad (one of rad, deg)" in str(err)


def test_other_unit_is_converted(tmp_path: Path, raw: dict[str, Any]) -> None:
    data = copy.deepcopy(raw)
    data["hull"]["length"] = {"value": 0.0751, "unit": "km", "source": "test"}
    assert load_vehicle(_write(tmp_path, data)).hull.length == pytest.approx(75.1)


def test_negative_mass_is_out_of_range(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["mass"]["total_mass"].update(value=-5))
    assert err.key == "mass.total_mass.value"
    assert "expected a value > 0 kg" in str(err) and "-5" in str(err)


def test_swivel_limit_above_180_deg(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw,
                 lambda d: d["propulsion"]["side_swivel_max"].update(value=190))
    assert err.key == "propulsion.side_swivel_max.value"
    assert "<= 3.14159 rad" in str(err) and "190" in str(err)


def test_swivel_min_above_max(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw,
                 lambda d: d["propulsion"]["side_swivel_min"].update(value=130))
    assert err.key == "propulsion.side_swivel_max"
    assert "above side_swivel_min" in str(err)


def test_missing_source(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"]["max_diameter"].pop("source"))
    assert err.key == "hull.max_diameter.source"


def test_value_not_a_number(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"]["length"].update(value="long"))
    assert "expected a finite number" in str(err)


def test_bare_number_instead_of_quantity(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"].update(length=75.1))
    assert err.key == "hull.length" and "unit of m" in str(err)


def test_vector_of_wrong_length(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["mass"]["cg"].update(value=[0.0]))
    assert err.key == "mass.cg.value" and "list of 2 numbers" in str(err)


def test_integer_field(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw, lambda d: d["hull"].update(crossflow_gauss_points=0))
    assert err.key == "hull.crossflow_gauss_points" and "integer in [1, 24]" in str(err)


def test_table_not_increasing(tmp_path: Path, raw: dict[str, Any]) -> None:
    def edit(d: dict[str, Any]) -> None:
        d["propulsion"]["max_thrust_per_engine"]["points"][2][0] = 5
    err = _error(tmp_path, raw, edit)
    assert err.key == "propulsion.max_thrust_per_engine.points[2][0]"
    assert "strictly increasing" in str(err)


def test_table_wrong_unit(tmp_path: Path, raw: dict[str, Any]) -> None:
    err = _error(tmp_path, raw,
                 lambda d: d["propulsion"]["max_thrust_per_engine"].update(y_unit="kg"))
    assert err.key == "propulsion.max_thrust_per_engine.y_unit"
    assert "unit of N" in str(err)


def test_unreadable_and_malformed_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_vehicle(tmp_path / "absent.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("hull: [1, 2\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="valid YAML"):
        load_vehicle(bad)
    bad.write_text("- 1\n- 2\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="mapping at the top level"):
        load_vehicle(bad)


def test_yaml_exponent_hint(tmp_path: Path, raw: dict[str, Any]) -> None:
    data = copy.deepcopy(raw)
    data["mass"]["pitch_inertia_cg"]["value"] = "4.0e6"
    with pytest.raises(ConfigError, match=r"write 2.5e\+6"):
        load_vehicle(_write(tmp_path, data))


@dataclass(frozen=True)
class _Wind:
    speed: float = quantity("m/s", ge=0.0, le=30.0)
    seed: int = integer(ge=0, default=7)


@dataclass(frozen=True)
class _Scenario:
    name: str
    wind: _Wind
    duration: float = quantity("s", gt=0.0, default=600.0)


def test_generic_builder_for_other_files(tmp_path: Path) -> None:
    """The machinery scenarios will use: defaults, units, nested sections, no sources."""
    path = tmp_path / "scenario.yaml"
    path.write_text("name: test\nwind: {speed: {value: 10, unit: kt}}\n", encoding="utf-8")
    sc = load_dataclass(_Scenario, path)
    assert sc.wind.speed == pytest.approx(5.1444, rel=1e-4)
    assert sc.wind.seed == 7 and sc.duration == 600.0
    with pytest.raises(ConfigError) as info:
        build_dataclass(_Scenario, {"name": "x", "wind": {"speed": {"value": 40, "unit": "m/s"}}},
                        file="s.yaml")
    assert str(info.value).startswith("s.yaml: wind.speed.value: expected a value >= 0 and "
                                      "<= 30 m/s (SI)")
