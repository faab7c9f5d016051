"""The conventional baseline landing controller (airship_dt_control.synthesis.baseline):
configuration, reference path, actuator limits of its commands, the calm default landing,
and the factory that builds it beside the DT controller."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from airship_dt_control.synthesis.baseline import (
    BaselineController,
    ReferencePath,
    load_baseline_config,
)
from airship_dt_control.synthesis.factory import KINDS, make_controller
from airship_sim.dynamics import STATE_NAMES
from airship_sim.errors import ConfigError
from airship_sim.scenario import load_scenario
from airship_sim.simulation import SimulationResult, simulate

ROOT = Path(__file__).resolve().parents[1]
IDX = {n: i for i, n in enumerate(STATE_NAMES)}


@pytest.fixture(scope="module")
def calm() -> tuple[BaselineController, SimulationResult]:
    sc = load_scenario(ROOT / "msg_configs" / "scenarios" / "default_landing.yaml")
    ctl = BaselineController(sc)
    return ctl, simulate(sc, ctl)


def test_config_loads_and_rejects_unknown_keys(tmp_path: Path) -> None:
    cfg = load_baseline_config()
    assert cfg.reference.final_descent_rate > 0.0
    assert math.isclose(cfg.along_track.velocity_gain,
                        2 * cfg.along_track.damping * cfg.along_track.natural_frequency)
    bad = tmp_path / "baseline.yaml"
    text = (ROOT / "msg_configs" / "baseline.yaml").read_text(encoding="utf-8")
    bad.write_text(text.replace("pitch:\n", "pitch:\n  gain_typo: {value: 1, unit: \"1\"}\n",
                                1), encoding="utf-8")
    with pytest.raises(ConfigError, match="gain_typo"):
        load_baseline_config(bad)
    bad.write_text(text.replace("final_descent_rate: {value: 0.2, unit: m/s",
                                "final_descent_rate: {value: 0.2, unit: deg"), encoding="utf-8")
    with pytest.raises(ConfigError, match="final_descent_rate"):
        load_baseline_config(bad)


def test_reference_path_joins_start_hover_and_final_descent() -> None:
    cfg = load_baseline_config().reference
    ref = ReferencePath.plan(0.0, 8.0, 120.0, 0.0, 1000.0, 180.0, 10.45, cfg,
                             lambda v: 0.2)
    x0, v0, a0 = ref.along_track(0.0)
    assert (x0, v0, a0) == pytest.approx((0.0, 8.0, 0.0))
    assert ref.along_track(ref.t_along) == (1000.0, 0.0, 0.0)
    xe, ve, _ = ref.along_track(ref.t_along - 1e-9)
    assert xe == pytest.approx(1000.0, abs=1e-6) and abs(ve) < 1e-6
    h, vz, _ = ref.vertical(ref.t_final - 1e-9)
    assert h == pytest.approx(10.45 + cfg.hover_clearance, abs=1e-6)
    assert vz == pytest.approx(-cfg.final_descent_rate, abs=1e-6)
    assert ref.vertical(ref.t_final + 10.0)[0] == pytest.approx(
        10.45 + cfg.hover_clearance - 10.0 * cfg.final_descent_rate)
    ts = np.linspace(0.0, ref.t_along, 400)
    assert min(ref.along_track(t)[1] for t in ts) > -0.05  # never flies backwards
    # a braking limit stretches the along-track reference (and everything after it)
    slow = ReferencePath.plan(0.0, 8.0, 120.0, 0.0, 1000.0, 180.0, 10.45, cfg,
                              lambda v: 0.06)
    assert slow.t_along > ref.t_along
    assert max(-slow.along_track(t)[2] for t in np.linspace(0, slow.t_along, 400)) <= 0.0601
    with pytest.raises(ValueError, match="no time"):
        ReferencePath.plan(0.0, 8.0, 120.0, 0.0, 1000.0, 5.0, 10.45, cfg)


def test_commands_respect_the_actuator_limits(calm: tuple[BaselineController,
                                                          SimulationResult]) -> None:
    ctl, res = calm
    lim = res.scenario.actuator_limits
    tau = res.scenario.vehicle.propulsion.swivel_time_constant
    cmd = res.commands
    eps = 1e-12
    assert np.all((cmd[:, 0] >= lim.side_swivel_min - eps)
                  & (cmd[:, 0] <= lim.side_swivel_max + eps))
    assert np.all((cmd[:, 2] >= lim.rear_swivel_min - eps)
                  & (cmd[:, 2] <= lim.rear_swivel_max + eps))
    for j in (1, 3):
        assert np.all((cmd[:, j] >= lim.lever_min - eps) & (cmd[:, j] <= lim.lever_max + eps))
    assert np.all(np.abs(cmd[:, 4]) <= lim.elevator + eps)
    # swivel commands stay within rate * servo time constant of the actual swivel, so the
    # first-order servo never moves faster than the 5 deg/s limit
    for j, name in ((0, "mu_side"), (2, "mu_rear")):
        gap = np.abs(cmd[1:, j] - res.states[:-1, IDX[name]])
        assert np.all(gap <= lim.swivel_rate * tau * (1 + 1e-9))
        assert np.all(np.abs(np.diff(res.states[:, IDX[name]]))
                      <= lim.swivel_rate * np.diff(res.t) * (1 + 1e-6) + 1e-12)
    assert not res.limits_hit & {"command_clamped", "swivel_rate_limited"}
    assert len(ctl.reports) == len(res.t) - 1
    assert all(r.solve_ms >= 0.0 for r in ctl.reports)
    assert {r.mode for r in ctl.reports} <= {"APPROACH", "HOVER", "FINAL_DESCENT"}


def test_calm_default_landing_within_limits(calm: tuple[BaselineController,
                                                        SimulationResult]) -> None:
    _, res = calm
    td = res.touchdown
    assert res.outcome == "touchdown" and td is not None
    assert 0.0 < td.sink_rate <= 0.5
    assert abs(td.along_track_error) <= 5.0
    assert abs(td.pitch) <= math.radians(5.0)
    assert abs(td.ground_speed) <= 1.0
    assert td.within_limits


def test_factory_builds_both_kinds_and_rejects_others() -> None:
    sc = load_scenario(ROOT / "msg_configs" / "scenarios" / "short_landing.yaml")
    assert KINDS == ("dt", "baseline")
    assert isinstance(make_controller("baseline", sc), BaselineController)
    dt_ctl = make_controller("dt", sc)
    assert callable(dt_ctl) and hasattr(dt_ctl, "reports")
    with pytest.raises(ValueError, match="dt, baseline"):
        make_controller("pid", sc)


def test_ros_adapter_finds_the_baseline() -> None:
    from airship_dt_control.ros.controllers import build_controller

    sc = load_scenario(ROOT / "msg_configs" / "scenarios" / "short_landing.yaml")
    assert isinstance(build_controller("baseline", sc), BaselineController)


def test_reset_forgets_the_run() -> None:
    sc = load_scenario(ROOT / "msg_configs" / "scenarios" / "short_landing.yaml")
    sc = dataclasses.replace(sc, max_time=5.0)
    ctl = BaselineController(sc)
    first = simulate(sc, ctl)
    ctl.reset()
    assert ctl.reports == [] and ctl.reference is None
    again = simulate(sc, ctl)
    np.testing.assert_array_equal(first.commands, again.commands)
