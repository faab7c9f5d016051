"""Generic YAML loading into validated, frozen dataclasses with units (SI inside).

The vehicle file (``msg_configs/zeppelin_nt.yaml``) and the scenario files use
the same machinery:

* :func:`load_yaml_file` reads a file into a mapping (ConfigError if it cannot);
* a frozen dataclass declares its fields with :func:`quantity` (a number or a
  fixed-length vector with a unit and a range), :func:`table` (a 1-D table
  y(x) with units on both axes), :func:`integer`, or as a plain ``str`` /
  ``bool`` / nested dataclass;
* :func:`build_dataclass` checks a mapping against the dataclass (missing key,
  unknown key, wrong unit, out-of-range value, wrong type) and returns the
  instance with every quantity converted to SI.

YAML scheme of a quantity (``source`` and ``note`` are free text; ``source``
is required when the builder is called with ``require_source=True``)::

    length: {value: 75.1, unit: m, source: "type certificate data"}
    side_propeller: {value: [8.65, 3.5], unit: m, source: "model data"}

and of a table::

    max_thrust: {x_unit: m/s, y_unit: kN, source: "...",
                 points: [[0, 3.6], [10, 3.67], [36, 3.09]]}

Every error is a :class:`~airship_sim.errors.ConfigError` naming the file, the
dotted key path and what was expected.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import yaml

from .errors import ConfigError

__all__ = [
    "UNITS",
    "IntegerSpec",
    "QuantitySpec",
    "Table",
    "TableSpec",
    "build_dataclass",
    "integer",
    "load_dataclass",
    "load_yaml_file",
    "quantity",
    "table",
    "to_si",
]

T = TypeVar("T")

_DEG = math.pi / 180.0

#: Accepted units: name -> (SI unit it converts to, factor to SI).
#: The SI unit string doubles as the dimension's name in messages.
UNITS: dict[str, tuple[str, float]] = {
    "1": ("1", 1.0), "-": ("1", 1.0), "%": ("1", 0.01),
    "m": ("m", 1.0), "km": ("m", 1000.0), "ft": ("m", 0.3048),
    "kg": ("kg", 1.0), "t": ("kg", 1000.0),
    "kg m^2": ("kg m^2", 1.0), "t m^2": ("kg m^2", 1000.0),
    "m^2": ("m^2", 1.0), "m^3": ("m^3", 1.0), "m^5": ("m^5", 1.0),
    "rad": ("rad", 1.0), "deg": ("rad", _DEG),
    "rad/s": ("rad/s", 1.0), "deg/s": ("rad/s", _DEG), "1/s": ("1/s", 1.0),
    "m^2/rad": ("m^2/rad", 1.0), "m^2/deg": ("m^2/rad", 1.0 / _DEG),
    "N": ("N", 1.0), "kN": ("N", 1000.0),
    "W": ("W", 1.0), "kW": ("W", 1000.0), "hp": ("W", 745.699872),
    "s": ("s", 1.0), "min": ("s", 60.0), "h": ("s", 3600.0),
    "m/s": ("m/s", 1.0), "km/h": ("m/s", 1.0 / 3.6), "kt": ("m/s", 1852.0 / 3600.0),
    "m/s^2": ("m/s^2", 1.0),
    "kg/m^3": ("kg/m^3", 1.0),
    "Pa": ("Pa", 1.0), "hPa": ("Pa", 100.0),
    "K": ("K", 1.0),
}

_QUANTITY_KEYS = ("value", "unit", "source", "note")
_TABLE_KEYS = ("x_unit", "y_unit", "points", "source", "note")


def to_si(value: float, unit: str) -> float:
    """``value`` in ``unit`` converted to SI (KeyError for an unknown unit)."""
    return value * UNITS[unit][1]


def _units_of(si_unit: str) -> list[str]:
    return [name for name, (si, _) in UNITS.items() if si == si_unit]


# --- field specifications ----------------------------------------------------------


@dataclass(frozen=True)
class QuantitySpec:
    """A number (``length`` None) or a vector of ``length`` numbers, with a unit.

    Bounds are in SI: ``ge``/``le`` inclusive, ``gt``/``lt`` exclusive.
    """

    si_unit: str
    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None
    length: int | None = None
    doc: str = ""

    def range_text(self) -> str:
        parts = []
        if self.ge is not None:
            parts.append(f">= {self.ge:g}")
        if self.gt is not None:
            parts.append(f"> {self.gt:g}")
        if self.le is not None:
            parts.append(f"<= {self.le:g}")
        if self.lt is not None:
            parts.append(f"< {self.lt:g}")
        return " and ".join(parts) + f" {self.si_unit} (SI)" if parts else "any value"

    def in_range(self, v: float) -> bool:
        return ((self.ge is None or v >= self.ge) and (self.gt is None or v > self.gt)
                and (self.le is None or v <= self.le) and (self.lt is None or v < self.lt))


@dataclass(frozen=True)
class TableSpec:
    """A 1-D table y(x): x strictly increasing, both axes with units and ranges."""

    x: QuantitySpec
    y: QuantitySpec
    min_points: int = 2


@dataclass(frozen=True)
class IntegerSpec:
    """An integer within [ge, le]."""

    ge: int | None = None
    le: int | None = None


@dataclass(frozen=True)
class Table:
    """A 1-D table y(x) in SI units (x strictly increasing)."""

    x: tuple[float, ...]
    y: tuple[float, ...]
    source: str = ""


def quantity(si_unit: str, *, ge: float | None = None, gt: float | None = None,
             le: float | None = None, lt: float | None = None, length: int | None = None,
             doc: str = "", default: Any = dataclasses.MISSING) -> Any:
    """A dataclass field holding an SI number (or a vector of ``length``) read with units."""
    spec = QuantitySpec(si_unit, ge, gt, le, lt, length, doc)
    if si_unit not in {si for si, _ in UNITS.values()}:
        raise ValueError(f"unknown SI unit {si_unit!r} in a field specification")
    return field(default=default, metadata={"spec": spec})


def table(x_unit: str, y_unit: str, *, x_ge: float | None = None, y_ge: float | None = None,
          y_gt: float | None = None, min_points: int = 2) -> Any:
    """A dataclass field holding a :class:`Table` with units on both axes."""
    return field(metadata={"spec": TableSpec(QuantitySpec(x_unit, ge=x_ge),
                                             QuantitySpec(y_unit, ge=y_ge, gt=y_gt),
                                             min_points)})


def integer(*, ge: int | None = None, le: int | None = None,
            default: Any = dataclasses.MISSING) -> Any:
    """A dataclass field holding an integer within [ge, le]."""
    return field(default=default, metadata={"spec": IntegerSpec(ge, le)})


# --- reading ------------------------------------------------------------------------


def load_yaml_file(path: str | Path) -> dict[str, Any]:
    """Read a YAML file whose top level is a mapping; ConfigError if it cannot."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(str(p), "", f"cannot read the file ({exc.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(str(p), "", f"expected valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise ConfigError(str(p), "", f"expected a mapping at the top level, "
                          f"got {type(data).__name__}")
    return data


def load_dataclass(cls: type[T], path: str | Path, *, require_source: bool = False) -> T:
    """:func:`load_yaml_file` then :func:`build_dataclass` of the whole file."""
    return build_dataclass(cls, load_yaml_file(path), file=str(path),
                           require_source=require_source)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_keys(data: Mapping[str, Any], allowed: tuple[str, ...], required: tuple[str, ...],
                file: str, path: str) -> None:
    for k in data:
        if k not in allowed:
            raise ConfigError(file, _join(path, str(k)),
                              f"unknown key; expected one of {', '.join(allowed)}")
    for k in required:
        if k not in data:
            raise ConfigError(file, _join(path, k), "missing key")


def _read_unit(data: Mapping[str, Any], key: str, si_unit: str, file: str, path: str) -> float:
    unit = data[key]
    if not isinstance(unit, str) or UNITS.get(unit, ("", 0.0))[0] != si_unit:
        raise ConfigError(file, _join(path, key),
                          f"expected a unit of {si_unit} (one of {', '.join(_units_of(si_unit))})"
                          f", got {unit!r}")
    return UNITS[unit][1]


def _read_source(data: Mapping[str, Any], file: str, path: str, require: bool) -> str:
    source = data.get("source", "")
    if not isinstance(source, str) or (require and not source.strip()):
        raise ConfigError(file, _join(path, "source"), "expected a non-empty text naming "
                          "the source of the number")
    return source


def _scalar(v: Any, spec: QuantitySpec, factor: float, file: str, path: str) -> float:
    if not _is_number(v) or not math.isfinite(float(v)):
        hint = ""
        if isinstance(v, str):
            try:
                float(v)
                hint = " (YAML 1.1 reads 2.5e6 as text: write 2.5e+6)"
            except ValueError:
                pass
        raise ConfigError(file, path, f"expected a finite number, got {v!r}{hint}")
    si = float(v) * factor
    if not spec.in_range(si):
        raise ConfigError(file, path, f"expected a value {spec.range_text()}, got {v!r} "
                          f"(= {si:g} {spec.si_unit})")
    return si


def _read_quantity(data: Any, spec: QuantitySpec, file: str, path: str,
                   require_source: bool) -> float | tuple[float, ...]:
    if not isinstance(data, Mapping):
        raise ConfigError(file, path, f"expected a mapping {{value, unit, source}} with a "
                          f"unit of {spec.si_unit}, got {data!r}")
    required = ("value", "unit", "source") if require_source else ("value", "unit")
    _check_keys(data, _QUANTITY_KEYS, required, file, path)
    factor = _read_unit(data, "unit", spec.si_unit, file, path)
    _read_source(data, file, path, require_source)
    value = data["value"]
    vpath = _join(path, "value")
    if spec.length is None:
        return _scalar(value, spec, factor, file, vpath)
    if not isinstance(value, list) or len(value) != spec.length:
        raise ConfigError(file, vpath, f"expected a list of {spec.length} numbers, "
                          f"got {value!r}")
    return tuple(_scalar(v, spec, factor, file, f"{vpath}[{i}]") for i, v in enumerate(value))


def _read_table(data: Any, spec: TableSpec, file: str, path: str,
                require_source: bool) -> Table:
    if not isinstance(data, Mapping):
        raise ConfigError(file, path, "expected a mapping {x_unit, y_unit, points, source}")
    required = ("x_unit", "y_unit", "points") + (("source",) if require_source else ())
    _check_keys(data, _TABLE_KEYS, required, file, path)
    fx = _read_unit(data, "x_unit", spec.x.si_unit, file, path)
    fy = _read_unit(data, "y_unit", spec.y.si_unit, file, path)
    source = _read_source(data, file, path, require_source)
    points = data["points"]
    ppath = _join(path, "points")
    if not isinstance(points, list) or len(points) < spec.min_points:
        raise ConfigError(file, ppath, f"expected a list of at least {spec.min_points} "
                          f"[x, y] pairs")
    xs: list[float] = []
    ys: list[float] = []
    for i, pt in enumerate(points):
        if not isinstance(pt, list) or len(pt) != 2:
            raise ConfigError(file, f"{ppath}[{i}]", f"expected an [x, y] pair, got {pt!r}")
        xs.append(_scalar(pt[0], spec.x, fx, file, f"{ppath}[{i}][0]"))
        ys.append(_scalar(pt[1], spec.y, fy, file, f"{ppath}[{i}][1]"))
        if i and xs[-1] <= xs[-2]:
            raise ConfigError(file, f"{ppath}[{i}][0]", "expected x strictly increasing")
    return Table(tuple(xs), tuple(ys), source)


def build_dataclass(cls: type[T], data: Any, *, file: str = "<dict>", path: str = "",
                    require_source: bool = False) -> T:
    """Build the frozen dataclass ``cls`` from the mapping ``data``, checking everything.

    Fields declared with :func:`quantity`, :func:`table` or :func:`integer` are read
    with their spec; a field whose type is a dataclass is a nested section; ``str``
    and ``bool`` fields are plain values. Fields with defaults may be omitted.
    Raises ConfigError naming ``file``, the key path and the expectation.
    """
    if not isinstance(data, Mapping):
        raise ConfigError(file, path, f"expected a mapping (section {cls.__name__}), "
                          f"got {data!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    hints = typing.get_type_hints(cls)
    for k in data:
        if k not in fields:
            raise ConfigError(file, _join(path, str(k)),
                              f"unknown key; expected one of {', '.join(fields)}")
    values: dict[str, Any] = {}
    for name, f in fields.items():
        key = _join(path, name)
        if name not in data:
            if (f.default is dataclasses.MISSING
                    and f.default_factory is dataclasses.MISSING):
                raise ConfigError(file, key, "missing key")
            continue
        raw = data[name]
        spec = f.metadata.get("spec")
        hint = hints[name]
        if isinstance(spec, QuantitySpec):
            values[name] = _read_quantity(raw, spec, file, key, require_source)
        elif isinstance(spec, TableSpec):
            values[name] = _read_table(raw, spec, file, key, require_source)
        elif isinstance(spec, IntegerSpec):
            if not isinstance(raw, int) or isinstance(raw, bool) or \
                    (spec.ge is not None and raw < spec.ge) or \
                    (spec.le is not None and raw > spec.le):
                raise ConfigError(file, key, f"expected an integer in [{spec.ge}, {spec.le}]"
                                  f", got {raw!r}")
            values[name] = raw
        elif isinstance(hint, type) and dataclasses.is_dataclass(hint):
            values[name] = build_dataclass(hint, raw, file=file, path=key,
                                           require_source=require_source)
        elif hint is str or (isinstance(hint, types.UnionType) and str in hint.__args__):
            if not isinstance(raw, str):
                raise ConfigError(file, key, f"expected a text, got {raw!r}")
            values[name] = raw
        elif hint is bool:
            if not isinstance(raw, bool):
                raise ConfigError(file, key, f"expected true or false, got {raw!r}")
            values[name] = raw
        else:  # a field type this builder does not know: a programming error
            raise TypeError(f"{cls.__name__}.{name}: no reader for type {hint!r}")
    return cls(**values)
