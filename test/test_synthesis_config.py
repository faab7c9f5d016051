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
    ("planning_tol: {value: 1.0e-9,", "planning_tol: {value: -1,", "planning_tol"),
    ("terminal_floor: {value: 12, unit: s,", "terminal_floor: {value: 12, unit: m,",
     "terminal_floor"),
    ("line_search_trials: 6", "line_search_trials: 2.5", "line_search_trials"),
    ("rti_anchor: true", "rti_anchor: yes please", "rti_anchor"),
    ("  sink: {value: 1.0,", "  sink: {value: -1.0,", "weights.sink"),
    ("level_pitch: true", "level_pitch: true\nlevel_pitchh: true", "level_pitchh"),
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
    bad.write_text(FILE.read_text().replace("final_descent_commit_height:",
                                            "final_descent_commit_heigth:"))
    with pytest.raises(ConfigError) as err:
        load_synthesis_config(bad)
    back = pickle.loads(pickle.dumps(err.value))
    assert type(back) is ConfigError and str(back) == str(err.value)
    assert (back.file, back.key) == (err.value.file, err.value.key)
    assert "final_descent_commit_heigth" in str(back)
