"""The replay check's tolerance (airship_dt_control.ros.replay_check) on synthetic cycles and
test controllers: no bag, no ROS processes. Nothing here depends on the bits of one CPU: the
recordings are made by the same code in the same process, and the assertions compare with
margins of orders of magnitude."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from airship_dt_control.ros import replay_check as rc
from airship_dt_control.ros.controllers import control_info
from airship_sim.control import Command, ControlInfo, CycleMode, CycleReport
from airship_sim.dynamics import STATE_NAMES
from airship_sim.ros.messages import COMMAND_NAMES, ActuatorCommand
from airship_sim.scenario import Scenario, load_scenario, scenario_dir

#: the first state entry of every synthetic cycle: :class:`Switch` flips exactly there
X0 = 3.0


class _Base:
    """A controller of the contract with one report per call."""

    def __init__(self, scenario: Scenario) -> None:
        self.reports: list[CycleReport] = []
        self.last_report: CycleReport | None = None
        self._t = float(scenario.landing.landing_time)

    def _report(self, t: float) -> None:
        self.last_report = CycleReport(time=t, mode=CycleMode.OK, landing_time=self._t)
        self.reports.append(self.last_report)

    @property
    def planned_landing_time(self) -> float:
        return self._t

    def predicted_path(self, t: float, state: Any) -> np.ndarray:
        return np.zeros((0, 3))


class Smooth(_Base):
    """Commands smooth in the state, with a warm start carried from cycle to cycle (an
    iteration that converges to 1e-12 from the last cycle's answer)."""

    def __init__(self, scenario: Scenario) -> None:
        super().__init__(scenario)
        self._y = 0.0

    def __call__(self, t: float, x: Any, info: ControlInfo) -> Command:
        target = math.sin(0.1 * float(np.sum(x))) + 0.01 * info.wind_u
        y = self._y
        while abs(y - target) > 1e-12:
            y += 0.5 * (target - y)
        self._y = y
        self._report(t)
        return Command(side_swivel=y, side_lever=0.5 + 1e-3 * math.exp(-x[1] ** 2),
                       rear_swivel=0.0, rear_lever=0.3, elevator=1e-2 * info.wind_w)


class Switch(Smooth):
    """:class:`Smooth` with a discrete switch of the side lever exactly at the recorded
    first state entry: last-bit differences decide its command."""

    def __call__(self, t: float, x: Any, info: ControlInfo) -> Command:
        cmd = super().__call__(t, x, info)
        return Command(cmd.side_swivel, 1.0 if x[0] > X0 else 0.0, cmd.rear_swivel,
                       cmd.rear_lever, cmd.elevator)


def smooth(scenario: Scenario) -> Smooth:
    return Smooth(scenario)


def switch(scenario: Scenario) -> Switch:
    return Switch(scenario)


@pytest.fixture(scope="module")
def scenario() -> Scenario:
    return load_scenario(scenario_dir() / "short_landing.yaml")


def _cycles(scenario: Scenario, n: int = 40) -> list[rc.ReplayCycle]:
    rng = np.random.default_rng(7)
    out = []
    for k in range(n):
        x = rng.normal(size=len(STATE_NAMES))
        x[0] = X0
        info = control_info(scenario, 0.1 * k, k, False, *rng.normal(size=2))
        out.append(rc.ReplayCycle(k * 100_000_000, x, info, None))
    return out


def _recorded(cycles: list[rc.ReplayCycle], commands: np.ndarray) -> list[rc.ReplayCycle]:
    return [rc.ReplayCycle(c.ns, c.state, c.info,
                           ActuatorCommand(*(float(v) for v in u)))
            for c, u in zip(cycles, commands, strict=True)]


def test_perturbation_sizes_are_log_spaced_over_a_decade() -> None:
    sizes = rc.perturbation_sizes(1e-14, 5)
    assert sizes[0] == pytest.approx(1e-14) and sizes[-1] == pytest.approx(1e-15)
    ratios = np.diff(np.log10(sizes))
    assert np.allclose(ratios, -0.25)
    assert rc.perturbation_sizes(2e-14, 1) == [2e-14]


def test_derive_tolerance_is_the_safety_factor_times_change_plus_eps() -> None:
    nominal = np.array([[1.0, 0.0, -2.0], [0.5, 0.0, 4.0]])
    p1 = nominal + np.array([[1e-10, 0.0, 0.0], [0.0, 0.0, -3e-9]])
    p2 = nominal + np.array([[-2e-10, 0.0, 0.0], [0.0, 0.0, 1e-9]])
    tol = rc.derive_tolerance(nominal, [p1, p2], safety_factor=10.0)
    eps = np.finfo(float).eps
    assert tol == pytest.approx([10 * (2e-10 + eps), 0.0, 10 * (3e-9 + 4 * eps)], rel=1e-6)
    assert np.array_equal(rc.max_change(nominal, [p1, p2])[1:2], [0.0])


def test_a_non_finite_command_is_an_infinite_change() -> None:
    nominal = np.array([[1.0, math.nan]])
    assert rc.max_change(nominal, [np.array([[math.nan, math.nan]])]).tolist() == [math.inf,
                                                                                   0.0]


def test_perturbed_runs_are_seeded(scenario: Scenario) -> None:
    cycles = _cycles(scenario)
    a = rc.run_controller(cycles, "test_replay_check:smooth", scenario, 1e-14, seed=3)
    b = rc.run_controller(cycles, "test_replay_check:smooth", scenario, 1e-14, seed=3)
    assert np.array_equal(a, b)
    assert a.shape == (len(cycles), len(COMMAND_NAMES))


def test_a_faithful_recording_passes_within_the_derived_tolerance(scenario: Scenario) -> None:
    cycles = _cycles(scenario)
    # the "recording machine": the same controller with last-bit differences in its inputs
    rec = rc.run_controller(cycles, "test_replay_check:smooth", scenario, 2e-16, seed=99)
    out = rc.compare(_recorded(cycles, rec), "test_replay_check:smooth", scenario)
    assert out["ok"], out
    assert out["derived"] and out["cycles_compared"] == len(cycles)
    tol, diff = out["tolerance_by_entry"], out["max_abs_diff_by_entry"]
    assert all(diff[n] <= tol[n] for n in COMMAND_NAMES)
    # the tolerance follows the controller: small, but not below the eps floor
    assert 0.0 < tol["mu_side_cmd"] < 1e-8
    assert tol["lever_rear_cmd"] == pytest.approx(10 * np.finfo(float).eps * 0.3)
    assert out["ill_conditioned"] == []


def test_a_changed_controller_is_a_mismatch(scenario: Scenario) -> None:
    cycles = _cycles(scenario)
    rec = rc.run_controller(cycles, "test_replay_check:smooth", scenario)
    rec[25:, 0] += 1e-6          # a real change, from one cycle on
    out = rc.compare(_recorded(cycles, rec), "test_replay_check:smooth", scenario)
    assert not out["ok"]
    assert out["max_abs_diff_by_entry"]["mu_side_cmd"] == pytest.approx(1e-6, rel=1e-6)
    assert out["worst_time_by_entry"]["mu_side_cmd"] >= 2.5 - 1e-9


def test_a_fixed_tolerance_skips_the_perturbed_runs(scenario: Scenario) -> None:
    cycles = _cycles(scenario)
    rec = rc.run_controller(cycles, "test_replay_check:smooth", scenario)
    out = rc.compare(_recorded(cycles, rec), "test_replay_check:smooth", scenario,
                     tolerance=0.0)
    assert out["ok"] and not out["derived"] and out["sensitivity_by_entry"] == {}
    assert out["max_abs_diff"] == 0.0


def test_a_switch_within_rounding_is_ill_conditioned(scenario: Scenario) -> None:
    cycles = _cycles(scenario)
    rec = rc.run_controller(cycles, "test_replay_check:switch", scenario)
    out = rc.compare(_recorded(cycles, rec), "test_replay_check:switch", scenario)
    assert not out["ok"]
    assert out["ill_conditioned"] == ["lever_side_cmd"]
    assert 0.0 <= out["ill_conditioned_from"]["lever_side_cmd"] < 1.0   # at once


def test_states_without_a_recorded_command_are_run_but_not_compared(
        scenario: Scenario) -> None:
    cycles = _cycles(scenario, 10)
    rec = rc.run_controller(cycles, "test_replay_check:smooth", scenario)
    recorded = _recorded(cycles, rec)
    recorded[4] = rc.ReplayCycle(recorded[4].ns, recorded[4].state, recorded[4].info, None)
    out = rc.compare(recorded, "test_replay_check:smooth", scenario, tolerance=0.0)
    assert out["ok"] and out["cycles_compared"] == 9 and out["states_without_command"] == 1


@pytest.mark.parametrize("argv, message", [
    (["--perturbations", "0"], "--perturbations must be at least 1"),
    (["--perturbation", "1e-3"], "--perturbation must be in (0, 1e-6)"),
    (["--safety-factor", "0.5"], "--safety-factor must be at least 1"),
    (["--tolerance", "-1"], "--tolerance must be at least 0"),
])
def test_bad_arguments_exit_2(argv: list[str], message: str,
                              capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        rc.main(["no_such_bag", *argv])
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_help_states_the_tolerance_rule(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        rc.main(["--help"])
    text = capsys.readouterr().out
    assert "tol = F * (max over runs and cycles" in text and "--max-tolerance" in text
