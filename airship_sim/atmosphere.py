"""ISA troposphere (ICAO Standard Atmosphere, ISO 2533:1975), 0-11 km.

    T(h) = T0 - L h
    p(h) = p0 (T/T0)^(g0 / (R L))
    rho(h) = rho0 (T/T0)^(g0 / (R L) - 1)

h is the geopotential pressure altitude above mean sea level [m]. In the
model, altitude above the landing field is h = -z_E (earth axes, z down) and
the field elevation is added. :func:`isa_density` works on floats and on
traced expressions (a real-exponent power, analytic for T > 0), so the
aerodynamic terms of the right-hand side follow the density with altitude.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "GAS_CONSTANT_AIR",
    "LAPSE_RATE",
    "SEA_LEVEL_DENSITY",
    "SEA_LEVEL_PRESSURE",
    "SEA_LEVEL_TEMPERATURE",
    "STANDARD_GRAVITY",
    "isa_density",
    "isa_pressure",
    "isa_temperature",
]

#: Standard gravity g0 [m/s^2] (ISO 80000-3; ISA).
STANDARD_GRAVITY = 9.80665
#: ISA sea-level temperature T0 [K], pressure p0 [Pa] and density rho0 [kg/m^3].
SEA_LEVEL_TEMPERATURE = 288.15
SEA_LEVEL_PRESSURE = 101325.0
SEA_LEVEL_DENSITY = 1.225
#: ISA troposphere lapse rate L [K/m].
LAPSE_RATE = 0.0065
#: Specific gas constant of dry air R [J/(kg K)] (ISA value).
GAS_CONSTANT_AIR = 287.05287

_PRESSURE_EXPONENT = STANDARD_GRAVITY / (GAS_CONSTANT_AIR * LAPSE_RATE)  # 5.25588


def isa_temperature(h: Any) -> Any:
    """Temperature T [K] at pressure altitude h [m] (float or traced)."""
    return SEA_LEVEL_TEMPERATURE - LAPSE_RATE * h


def _theta(h: Any) -> Any:
    return 1.0 - (LAPSE_RATE / SEA_LEVEL_TEMPERATURE) * h


def isa_pressure(h: Any) -> Any:
    """Static pressure p [Pa] at pressure altitude h [m] (float or traced)."""
    return SEA_LEVEL_PRESSURE * _theta(h) ** _PRESSURE_EXPONENT


def isa_density(h: Any) -> Any:
    """Density rho [kg/m^3] at pressure altitude h [m] (float or traced).

    rho0 (1 - L h / T0)^(g0/(R L) - 1); on a traced h this is one real-power
    node, whose recurrence needs 1 - L h/T0 > 0 (true below 44 km).
    """
    return SEA_LEVEL_DENSITY * _theta(h) ** (_PRESSURE_EXPONENT - 1.0)
