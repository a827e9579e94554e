"""``read_log`` and ``analyse`` against ``stereoflight log --out F.json`` on every log the
repository keeps: the summary, the switches, the per-sample digits lost and every scheme's drift
equal the command line's to the bit."""

import json

import numpy as np
import pytest

import stereoflight as sf
from conftest import LOGS, every_log, run_cli

LOG_PATHS = every_log()


def bits(values):
    """An array's float64 bit patterns, NaN (the command line's null) as one pattern."""
    a = np.array(values, dtype=np.float64)
    a[np.isnan(a)] = np.nan
    return a.view(np.uint64)


def nulls(records, key, width=None):
    def value(r):
        v = r.get(key)
        if v is None:
            return [np.nan] * width if width else np.nan
        return v

    return [value(r) for r in records]


def test_every_kept_log_is_found():
    names = {p.name for p in LOG_PATHS}
    assert {"f16-loop.csv", "loop-250hz.ulg", "sample_log_small.ulg"} <= names


@pytest.mark.parametrize("path", LOG_PATHS, ids=lambda p: p.name)
def test_analyse_equals_the_command_line_to_the_bit(path, cli, tmp_path):
    out = tmp_path / "analysis.json"
    stdout = run_cli(cli, "log", path, "--out", out, "--threshold-deg", 55, "--hysteresis-deg", 1.5)
    document = json.loads(out.read_text())
    records = document.pop("samples")
    analysis = sf.analyse(sf.read_log(path), threshold_deg=55, hysteresis_deg=1.5)
    # The summary document, as printed and as written beside the samples.
    assert analysis.report == json.loads(stdout) == document
    assert analysis.summary["samples"] == len(records) == len(analysis.log)
    s = analysis.samples
    assert np.array_equal(bits(s["t"]), bits(nulls(records, "t")))
    for key, width in (("quaternion", 4), ("euler_deg", 3), ("nadir", 3), ("zenith", 3)):
        assert np.array_equal(bits(s[key]), bits(nulls(records, key, width))), key
    for key in ("digits_lost", "nadir_digits_lost", "zenith_digits_lost"):
        assert np.array_equal(bits(s[key]), bits(nulls(records, key))), key
    assert list(s["chart"]) == [r["chart"] for r in records]
    if "drift" in records[0]:
        assert set(s["drift"]) == {"exact", "three-regime", "two-regime", "euler", "quaternion"}
        for scheme, values in s["drift"].items():
            want = [r["drift"][scheme] for r in records]
            assert np.array_equal(bits(values), bits([np.nan if v is None else v for v in want])), scheme
    else:
        assert "drift" not in s and analysis.drift == {}


def test_a_log_reads_with_its_channels_and_frame():
    log = sf.read_log(LOGS / "jsbsim" / "f16-loop.csv")
    assert len(log) == 1921 and log.source["format"] == "jsbsim-csv"
    assert log.t[0] == 0.0 and np.all(np.diff(log.t) > 0)
    assert log.rates.shape == (1921, 3) and log.altitude.shape == (1921,)
    assert np.allclose(np.linalg.norm(log.quaternion, axis=1), 1.0, atol=1e-15)
    # The same attitudes; as_quat gives each normalised with its canonical sign, the log as
    # logged.
    signs = np.where(log.quaternion[:, :1] < 0, -1.0, 1.0)
    assert np.max(np.abs(log.attitude.as_quat() - signs * log.quaternion)) <= 2 * np.finfo(float).eps
    # A tailsitter's frame turns every attitude by 90° in pitch.
    turned = sf.read_log(LOGS / "jsbsim" / "f16-loop.csv", frame="rotate:0,90,0")
    assert np.allclose(turned.attitude.as_matrix(), log.attitude.as_matrix() @ sf.Attitude.from_euler([0, 90, 0], degrees=True).as_matrix(), atol=1e-15)


def test_a_mapped_csv_reads_as_the_command_line_maps_it(tmp_path, cli):
    csv = tmp_path / "mapped.csv"
    rows = ["time_ms,yaw,pitch,roll"] + [f"{10 * i},{i},{min(4 * i, 89)},0" for i in range(40)]
    csv.write_text("\n".join(rows) + "\n")
    mapping = {"time": "time_ms", "time_unit": "ms", "euler_deg": ["yaw", "pitch", "roll"]}
    analysis = sf.analyse(sf.read_log(csv, mapping=mapping))
    stdout = run_cli(cli, "log", csv, "--time", "time_ms", "--time-unit", "ms", "--euler-deg", "yaw,pitch,roll")
    assert analysis.report == json.loads(stdout)
    assert analysis.switches[0]["to"] == "zenith"


def test_the_per_sample_table_has_the_command_lines_csv_columns(cli, tmp_path):
    pd = pytest.importorskip("pandas")
    path = LOGS / "jsbsim" / "f16-loop.csv"
    out = tmp_path / "analysis.csv"
    run_cli(cli, "log", path, "--out", out)
    theirs = pd.read_csv(out)
    ours = sf.analyse(path).to_pandas()
    assert list(ours.columns) == list(theirs.columns)
    assert ours["chart"].tolist() == theirs["chart"].tolist()
    numeric = [c for c in theirs.columns if c != "chart"]
    assert np.array_equal(ours[numeric].to_numpy(), theirs[numeric].to_numpy(), equal_nan=True)
