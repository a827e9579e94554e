"""``integrate`` and ``simulate``: the command line's ``integrate`` and ``simulate`` on arrays."""

import json

import numpy as np
import pytest

import stereoflight as sf
from conftest import REPO, run_cli


def hammerhead_rates(steps):
    """Pull to the vertical, pivot in yaw, pull out: each segment π s of constant body rates."""
    return np.concatenate([np.tile(r, (steps, 1)) for r in ([0, 0.5, 0], [0, 0, 1.0], [0, 0.5, 0])])


def test_a_hammerhead_of_body_rates_switches_through_both_poles():
    steps = 314
    run = sf.integrate(sf.Attitude.from_euler([0, 0, 0]), hammerhead_rates(steps), np.pi / steps)
    assert len(run.attitude) == 3 * steps + 1 == len(run.t) == len(run.charts)
    assert [(s["from"], s["to"]) for s in run.switches] == [
        ("euler", "zenith"), ("zenith", "euler"), ("euler", "nadir"), ("nadir", "euler"),
    ]
    assert all(abs(abs(s["theta_deg"]) - 60.0) < 1.0 for s in run.switches)
    assert set(run.charts) == {"euler", "zenith", "nadir"}
    end = run.attitude[-1].as_euler()
    assert abs(abs(end[0]) - np.pi) < 1e-9
    # Each state is in the chart the scheme held it in: zenith coordinates nose-up.
    top = run.attitude[int(np.argmax(run.attitude.theta()))]
    assert top.theta(degrees=True) > 89.0 and run.charts[int(np.argmax(run.attitude.theta()))] == "zenith"


def test_every_scheme_reaches_the_exact_end_or_fails_as_the_paper_says():
    rates = np.tile([0.0, 0.5, 0.0], (628, 1))  # a whole loop in pitch, through both verticals
    start = sf.Attitude.from_euler([0, 0, 0])
    ends = {s: sf.integrate(start, rates, 0.02, scheme=s).attitude[-1] for s in sf.SCHEMES}
    exact = sf.Attitude.from_euler([0, 628 * 0.02 * 0.5, 0])
    for scheme in ("three-regime", "two-regime", "quaternion"):
        assert np.max(np.abs(ends[scheme].as_matrix() - exact.as_matrix())) < 1e-9, scheme


def test_the_same_numbers_as_the_command_lines_integrate(cli, tmp_path):
    scenario = {
        "initial": {"euler_deg": [0, 0, 0]},
        "dt": 0.01,
        "segments": [{"duration": 3.0, "body_rates": [0.0, 0.6, 0.0]}],
    }
    path = tmp_path / "pull.json"
    path.write_text(json.dumps(scenario))
    theirs = json.loads(run_cli(cli, "integrate", path))
    ours = sf.integrate(sf.Attitude.from_euler([0, 0, 0]), np.tile([0.0, 0.6, 0.0], (300, 1)), 0.01)
    assert np.array_equal(ours.attitude[-1].as_matrix(), np.array(theirs["final"]["matrix"]))
    assert ours.switches == theirs["switches"]


def test_a_scenario_flies_from_a_file_and_from_a_dict(cli, tmp_path):
    path = REPO / "assets" / "scenarios" / "hammerhead.toml"
    flown = sf.simulate(path)
    assert len(flown) > 10 and flown.switches
    out = tmp_path / "flight.csv"
    run_cli(cli, "simulate", path, "--out", out)
    pd = pytest.importorskip("pandas")
    theirs = pd.read_csv(out)
    ours = flown.to_pandas()
    for column in ("t", "altitude_m", "theta_deg", "qw", "shadow_error"):
        assert np.array_equal(ours[column].to_numpy(), theirs[column].to_numpy()), column
    assert ours["chart"].tolist() == theirs["chart"].tolist()
    dict_flight = sf.simulate({"aircraft": "extra300", "duration": 2.0})
    assert dict_flight.ended == "duration" and dict_flight["t"][-1] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="scenario"):
        sf.simulate({"aircraft": "concorde"})
    with pytest.raises(ValueError, match="valid: .toml, .json"):
        sf.simulate(REPO / "README.md")
