"""Bad arguments raise the exception that names them; odd but valid ones (other dtypes, views,
Fortran order) are copied and used."""

import numpy as np
import pytest

import stereoflight as sf
from conftest import LOGS


@pytest.mark.parametrize(
    "make, value, error, words",
    [
        (sf.Attitude.from_quat, [1.0, 0.0, 0.0], ValueError, "quat must have shape (4,) or (N, 4); got (3,)"),
        (sf.Attitude.from_quat, np.zeros((2, 3, 4)), ValueError, "got (2, 3, 4)"),
        (sf.Attitude.from_quat, np.zeros((0, 4)), ValueError, "quat is empty"),
        (sf.Attitude.from_quat, [0.0, 0.0, 0.0, 0.0], ValueError, "zero quaternion"),
        (sf.Attitude.from_quat, [[1, 0, 0, 0], [np.nan, 0, 0, 0]], ValueError, "quat[1] = [NaN, 0.0, 0.0, 0.0] is not finite"),
        (sf.Attitude.from_quat, [1, 0, 0, np.inf], ValueError, "not finite"),
        (sf.Attitude.from_quat, ["1", "0", "0", "0"], TypeError, "quat must hold real numbers; got dtype <U1"),
        (sf.Attitude.from_quat, np.array([1, 0, 0, 0], dtype=complex), TypeError, "complex128"),
        (sf.Attitude.from_quat, "1,0,0,0", TypeError, "got str"),
        (sf.Attitude.from_quat, [[1, 0, 0, 0], [1, 0, 0]], TypeError, "quat must be an array of real numbers"),
        (sf.Attitude.from_matrix, np.eye(3) * 2, ValueError, "matrix[0]: matrix is not orthonormal"),
        (sf.Attitude.from_matrix, np.diag([1.0, 1.0, -1.0]), ValueError, "determinant −1"),
        (sf.Attitude.from_matrix, np.eye(4), ValueError, "matrix must have shape (3, 3) or (N, 3, 3); got (4, 4)"),
        (sf.Attitude.from_euler, [[0, 0]], ValueError, "angles must have shape (3,) or (N, 3); got (1, 2)"),
        (sf.Attitude.from_nadir, [0, 0, np.nan], ValueError, "coordinates[0] = [0.0, 0.0, NaN] is not finite"),
        (sf.Attitude.from_zenith, None, TypeError, "dtype object"),
    ],
)
def test_bad_attitudes_name_the_argument(make, value, error, words):
    with pytest.raises(error) as raised:
        make(value)
    assert words in str(raised.value)


def test_other_dtypes_and_layouts_are_copied_not_refused():
    want = sf.Attitude.from_euler([[0.1, 0.2, 0.3]] * 6).as_quat()
    q = np.asfortranarray(np.repeat(want, 2, axis=1).astype(np.float32))[:, ::2]
    assert not q.flags.c_contiguous
    assert np.allclose(sf.Attitude.from_quat(q).as_quat(), want, atol=1e-7)
    assert np.array_equal(sf.Attitude.from_quat(np.array([[2, 0, 0, 0]], dtype=np.int8)).as_quat(), [[1.0, 0.0, 0.0, 0.0]])
    assert sf.Attitude.from_quat(np.array([1, 0, 0, 0], dtype=np.float32)).single
    big = np.zeros((10, 3, 3))
    big[:] = np.eye(3)
    assert len(sf.Attitude.from_matrix(big.transpose(0, 2, 1))) == 10


def test_indexing():
    a = sf.Attitude.from_euler(np.column_stack([np.linspace(0, 1, 10), np.zeros(10), np.zeros(10)]))
    assert a[3].single and np.allclose(a[3].as_euler(), [1 / 3, 0, 0])
    assert np.allclose(a[-1].as_euler(), [1, 0, 0])
    assert len(a[::2]) == 5 and len(a[np.arange(10) > 6]) == 3 and len(a[[0, 0, 1]]) == 3
    assert len(list(a)) == 10
    with pytest.raises(IndexError, match="index 10 is out of range for 10 attitudes"):
        a[10]
    with pytest.raises(IndexError, match="boolean index must have shape"):
        a[np.ones(3, dtype=bool)]
    with pytest.raises(IndexError):
        a["x"]
    with pytest.raises(TypeError, match="single attitude has no len"):
        len(a[0])
    with pytest.raises(TypeError):
        sf.Attitude(None)
    joined = sf.Attitude.concatenate([a[:2], a[5:]])
    assert len(joined) == 7


def test_bad_parameters():
    a = sf.Attitude.from_euler([0, 0, 0])
    with pytest.raises(ValueError, match=r"threshold_deg = 80.0 is out of range \(allowed 30–75\)"):
        a.chart(threshold_deg=80)
    with pytest.raises(TypeError, match="threshold_deg must be a number; got str"):
        a.chart(threshold_deg="60")
    with pytest.raises(ValueError, match="hysteresis_deg"):
        a.chart(hysteresis_deg=-1)
    with pytest.raises(ValueError, match=r"unknown vertical 'zero' \(valid: nan, canonical\)"):
        a.as_euler(vertical="zero")
    with pytest.raises(ValueError, match="unknown chart 'polar'"):
        a.singular("polar")
    with pytest.raises(ValueError, match=r"t must have shape \(1,\)"):
        a.chart(t=[0.0, 1.0])
    with pytest.raises(ValueError, match="unknown scheme 'rk4'"):
        sf.integrate(a, [[0, 0, 0]], 0.01, scheme="rk4")
    with pytest.raises(ValueError, match="dt = -0.01 must be a positive"):
        sf.integrate(a, [[0, 0, 0]], -0.01)
    with pytest.raises(ValueError, match="dt = nan"):
        sf.integrate(a, [[0, 0, 0]], float("nan"))
    with pytest.raises(ValueError, match=r"body_rates\[1\] = \[NaN, 0.0, 0.0\] is not finite"):
        sf.integrate(a, [[0, 0, 0], [np.nan, 0, 0]], 0.01)
    with pytest.raises(ValueError, match="must be one attitude"):
        sf.integrate(sf.Attitude.from_euler([[0, 0, 0], [0, 0, 0]]), [[0, 0, 0]], 0.01)
    with pytest.raises(TypeError, match="stereoflight.Attitude"):
        sf.integrate([1, 0, 0, 0], [[0, 0, 0]], 0.01)


def test_bad_logs(tmp_path):
    with pytest.raises(FileNotFoundError) as missing:
        sf.read_log(tmp_path / "nowhere.ulg")
    assert missing.value.filename == str(tmp_path / "nowhere.ulg")
    with pytest.raises(IsADirectoryError):
        sf.read_log(tmp_path)
    with pytest.raises(TypeError, match="path must be a path"):
        sf.read_log(42)
    damaged = tmp_path / "damaged.ulg"
    damaged.write_bytes((LOGS / "ulog" / "loop-250hz.ulg").read_bytes()[:300])
    with pytest.raises(ValueError, match="damaged.ulg"):
        sf.read_log(damaged)
    garbage = tmp_path / "garbage.bin"
    garbage.write_bytes(bytes(range(256)) * 8)
    with pytest.raises(ValueError, match="neither a PX4 ULog"):
        sf.read_log(garbage)
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    with pytest.raises(ValueError, match="is empty"):
        sf.read_log(empty)
    unknown = tmp_path / "unknown.csv"
    unknown.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="no column mapping given"):
        sf.read_log(unknown)
    with pytest.raises(ValueError, match="unknown mapping key 'yaw'"):
        sf.read_log(unknown, mapping={"yaw": "a"})
    with pytest.raises(TypeError, match=r"mapping\['time'\]"):
        sf.read_log(unknown, mapping={"time": 1.5})
    with pytest.raises(ValueError, match="frame"):
        sf.read_log(LOGS / "jsbsim" / "f16-loop.csv", frame="sideways")
    with pytest.raises(ValueError, match=r"digits = 16.0 is out of range"):
        sf.analyse(LOGS / "jsbsim" / "f16-loop.csv", digits=16)


def test_a_fleet_keeps_going_past_a_bad_log(tmp_path):
    bad = tmp_path / "bad.ulg"
    bad.write_bytes(b"ULog\x01\x12\x35" + bytes(100))
    rows = sf.analyse_logs([LOGS / "jsbsim" / "f16-loop.csv", bad, tmp_path / "missing.csv"], workers=2)
    assert [r["path"] for r in rows] == [str(LOGS / "jsbsim" / "f16-loop.csv"), str(bad), str(tmp_path / "missing.csv")]
    assert rows[0]["error"] is None and rows[0]["samples"] == 1921
    assert "bad.ulg" in rows[1]["error"] and rows[1]["samples"] is None
    assert "missing.csv" in rows[2]["error"]
    assert set(rows[0]) == set(sf.FLEET_COLUMNS)
    with pytest.raises(ValueError, match="workers = 0"):
        sf.analyse_logs([bad], workers=0)
    with pytest.raises(TypeError, match=r"paths\[0\]"):
        sf.analyse_logs([3])


def test_the_widget_refuses_a_log_the_page_could_not_show(tmp_path):
    # No page is needed: the bytes are read in the kernel, as the page would read them, before
    # they are sent.
    w = sf.Widget(autoplay=False)
    damaged = tmp_path / "damaged.ulg"
    damaged.write_bytes((LOGS / "ulog" / "loop-250hz.ulg").read_bytes()[:300])
    with pytest.raises(ValueError, match="damaged.ulg"):
        w.load_log(damaged)
    with pytest.raises(ValueError, match="neither a PX4 ULog"):
        w.load_log(bytes(range(256)) * 8)
    with pytest.raises(FileNotFoundError):
        w.load_log(tmp_path / "nowhere.ulg")
    assert w._log == b"" and w._log_name == ""
    good = LOGS / "jsbsim" / "f16-loop.csv"
    w.load_log(good)
    assert w._log == good.read_bytes() and w._log_name == "f16-loop.csv"
    w.load_log(memoryview((LOGS / "ulog" / "loop-250hz.ulg").read_bytes()))
    assert w._log_name == "log" and w._log[:4] == b"ULog"
