"""The paper's figure command: the variants fly, the PNG and JSON are written whole,
a bad scenario is an error with nothing written."""

from __future__ import annotations

import json

import pytest

from airship_dt_control import paper_figure


@pytest.fixture(scope="module")
def figure_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("figure")
    assert paper_figure.main(["--out", str(out)]) == 0
    return out


def test_the_figure_and_its_figures_are_written(figure_dir):
    png = figure_dir / paper_figure.FIGURE_NAME
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(figure_dir.glob(".*"))  # no temporary file left behind
    summary = json.loads((figure_dir / paper_figure.SUMMARY_NAME).read_text())
    assert len(summary) == 2
    for label, figs in summary.items():
        # mu_AUT (elevator fixed) and the full synthesis both land within the limits
        assert figs["outcome"] == "touchdown", label
        assert figs["within_limits"], (label, figs)
        assert figs["touchdown_sink_rate_mps"] <= 0.1, (label, figs)
        assert abs(figs["touchdown_along_track_error_m"]) <= 1.0, (label, figs)


def test_a_bad_scenario_is_an_error_with_nothing_written(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nvehicle: nowhere.yaml\n")
    out = tmp_path / "out"
    assert paper_figure.main(["--out", str(out), "--scenario", str(bad)]) == 2
    assert "bad.yaml" in capsys.readouterr().err
    assert not out.exists()


def test_the_thrust_vector_variant_fixes_the_elevator():
    from airship_dt_control.synthesis import DTLandingController, SynthesisConfig
    from airship_sim.scenario import load_scenario

    program = paper_figure.THRUST_VECTOR_ONLY
    assert not program.elevator_free
    ctl = DTLandingController(load_scenario(), SynthesisConfig(program=program))
    # the elevator's coefficients are bounded to 0: every program keeps it there
    assert ctl.limits.lower[2] == ctl.limits.upper[2] == 0.0
