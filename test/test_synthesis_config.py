"""The synthesis settings file: msg_configs/synthesis.yaml into validated dataclasses."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest

from airship_dt_control.synthesis import SynthesisConfig, load_synthesis_config
from airship_sim.errors import ConfigError
from airship_sim.scenario import scenario_dir

FILE = scenario_dir().parent / "synthesis.yaml"


def test_the_deployed_file_equals_the_documented_defaults() -> None:
    assert load_synthesis_config() == SynthesisConfig()


@pytest.mark.parametrize(("old", "new", "key"), [
    ("planning_tol: {value: 1.0e-9,", "planning_tol: {value: -1,", "solver.planning_tol"),
    ("freeze_time: {value: 2.5, unit: s,", "freeze_time: {value: 2.5, unit: m,",
     "supervisor.freeze_time"),
    ("line_search_trials: 8", "line_search_trials: 2.5", "solver.line_search_trials"),
    ("elevator_free: true", "elevator_free: yes please", "program.elevator_free"),
    ("  sink: {value: 0.1,", "  sink: {value: -1.0,", "cost.sink"),
    ("  max_evaluations: 3", "  max_evaluations: 3\n  max_evaluationz: 3",
     "solver.max_evaluationz"),
])
def test_a_mistake_names_the_file_and_the_key(tmp_path: Path, old: str, new: str,
                                               key: str) -> None:
    text = FILE.read_text()
    assert old in text
    bad = tmp_path / "synthesis.yaml"
    bad.write_text(text.replace(old, new))
    with pytest.raises(ConfigError) as err:
        load_synthesis_config(bad)
    assert str(bad) in str(err.value) and key in str(err.value)


def test_a_config_error_crosses_a_process_pool_intact(tmp_path: Path) -> None:
    # the campaign runs its landings in worker processes: an error raised there is pickled
    bad = tmp_path / "synthesis.yaml"
    bad.write_text(FILE.read_text().replace("freeze_time:", "freeze_tme:"))
    with pytest.raises(ConfigError) as err:
        load_synthesis_config(bad)
    back = pickle.loads(pickle.dumps(err.value))
    assert type(back) is ConfigError and str(back) == str(err.value)
    assert (back.file, back.key) == (err.value.file, err.value.key)
    assert "freeze_tme" in str(back)
