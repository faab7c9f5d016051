"""ISA against the standard table; mass matrix, added masses, ballast drop, thrust fit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from airship_dt_control import dt
from airship_sim.aerodynamics import crossflow_stations, profile_radius
from airship_sim.atmosphere import isa_density, isa_pressure, isa_temperature
from airship_sim.propulsion import fit_thrust_polynomial, polynomial
from airship_sim.vehicle import (
    MassProperties,
    VehicleConfig,
    added_masses,
    ballast_drop,
    drop_tank,
    load_vehicle,
    mass_matrix,
)


@pytest.fixture(scope="module")
def vehicle() -> VehicleConfig:
    return load_vehicle()


# ICAO standard atmosphere table (ISO 2533): h [m], T [K], p [Pa], rho [kg/m^3]
ISA_TABLE = [
    (0.0, 288.15, 101325.0, 1.2250),
    (500.0, 284.90, 95461.0, 1.1673),
    (1000.0, 281.65, 89876.0, 1.1117),
    (2000.0, 275.15, 79501.0, 1.0066),
    (5000.0, 255.65, 54048.0, 0.73643),
    (11000.0, 216.65, 22632.0, 0.36392),
]


@pytest.mark.parametrize(("h", "temp", "pressure", "density"), ISA_TABLE)
def test_isa_against_standard_table(h: float, temp: float, pressure: float,
                                    density: float) -> None:
    assert isa_temperature(h) == pytest.approx(temp, abs=0.01)
    assert isa_pressure(h) == pytest.approx(pressure, rel=1e-3)
    assert isa_density(h) == pytest.approx(density, rel=1e-3)


def test_isa_density_traced_with_altitude_minus_z() -> None:
    model = dt.Model(lambda t, x, u, p: [isa_density(-x["z_e"])], ["z_e"], name="isa")
    traced = model.trace()
    assert "pow" in traced.graph.op
    for h in (0.0, 120.0, 1500.0):
        assert model.rhs_float(0.0, [-h])[0] == pytest.approx(isa_density(h), rel=1e-15)


def test_added_masses_match_model_table(vehicle: VehicleConfig) -> None:
    added = added_masses(vehicle.hull)
    assert added.displaced_mass == pytest.approx(10076.0, rel=1e-3)
    assert added.a11 == pytest.approx(550.0, rel=0.01)
    assert added.a33 == pytest.approx(9084.0, rel=0.01)
    assert added.a55 == pytest.approx(2.23e6, rel=0.01)


def test_mass_matrix(vehicle: VehicleConfig) -> None:
    props = MassProperties.from_config(vehicle)
    assert props.inertia_cv == pytest.approx(4.0e6 + 10376.0 * 16.0)
    assert props.inertia_cg == pytest.approx(4.0e6)
    added = added_masses(vehicle.hull)
    mm = mass_matrix(props, added)
    assert mm[0, 0] == pytest.approx(10376.0 + added.a11)
    assert mm[1, 1] == pytest.approx(10376.0 + added.a33)
    assert mm[0, 2] == mm[2, 0] == pytest.approx(10376.0 * 4.0)
    assert mm[1, 2] == mm[2, 1] == pytest.approx(0.0)
    assert mm[2, 2] == pytest.approx(props.inertia_cv + added.a55)
    assert np.all(np.linalg.eigvalsh(mm) > 0.0)


def test_ballast_drop_steps_mass_cg_inertia(vehicle: VehicleConfig) -> None:
    props = MassProperties.from_config(vehicle)
    tank = vehicle.ballast.main_tank
    after = drop_tank(props, tank)
    dm, (xb, zb) = 700.0, (13.5, 8.7)
    assert after.mass == pytest.approx(10376.0 - dm)
    assert after.cg_x == pytest.approx((10376.0 * 0.0 - dm * xb) / (10376.0 - dm))
    assert after.cg_z == pytest.approx((10376.0 * 4.0 - dm * zb) / (10376.0 - dm))
    assert after.inertia_cv == pytest.approx(props.inertia_cv - dm * (xb ** 2 + zb ** 2))
    assert after.static_heaviness == pytest.approx(300.0 - dm)
    half = ballast_drop(props, 100.0, xb, zb)
    assert half.mass == pytest.approx(10276.0)
    with pytest.raises(ValueError, match="dropped mass"):
        ballast_drop(props, -1.0, xb, zb)
    # drop about the CG leaves I_yG unchanged by the parallel-axis theorem
    at_cg = ballast_drop(props, 100.0, props.cg_x, props.cg_z)
    assert at_cg.inertia_cg == pytest.approx(props.inertia_cg, rel=1e-12)


def test_thrust_fit_follows_table(vehicle: VehicleConfig) -> None:
    table = vehicle.propulsion.max_thrust_per_engine
    coeffs = fit_thrust_polynomial(table, vehicle.propulsion.thrust_fit_degree)
    for v, t in zip(table.x, table.y, strict=True):
        assert polynomial(coeffs, v) == pytest.approx(t, rel=0.015)


def test_crossflow_stations_integrate_planform(vehicle: VehicleConfig) -> None:
    hull = vehicle.hull
    arms, areas = crossflow_stations(hull)
    a = 0.5 * hull.length
    planform, _ = quad(lambda x: 2.0 * profile_radius(hull, x), -a, a, limit=200)
    assert sum(areas) == pytest.approx(hull.crossflow_drag_coefficient * planform, rel=0.02)
    assert sum(ar * xi for ar, xi in zip(areas, arms, strict=True)) == pytest.approx(0.0,
                                                                                     abs=1e-9)
    # the fitted profile holds the envelope volume of the table
    volume, _ = quad(lambda x: math.pi * profile_radius(hull, x) ** 2, -a, a)
    assert volume == pytest.approx(hull.envelope_volume, rel=0.01)
