"""Files from strangers through the package: mutations of the kept logs, read and analysed, each
either a FlightLog with sound samples or a ValueError naming the file, never another exception
(a panic in the native module would arrive as pyo3's PanicException, which this refuses too).
The parsers themselves are fuzzed at length by tests/fuzz.rs; this holds the binding to them."""

import random
import time

import numpy as np

import stereoflight as sf
from conftest import every_log

SECONDS = 3.0


def mutate(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        kind = rng.randrange(5)
        at = rng.randrange(max(1, len(data)))
        if kind == 0 and data:
            data[at] ^= 1 << rng.randrange(8)
        elif kind == 1:
            data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
        elif kind == 2:
            del data[at:at + rng.randint(1, 4096)]
        elif kind == 3:
            data = data[:at]
        else:
            piece = data[at:at + rng.randint(1, 256)]
            data[at:at] = piece * rng.randint(1, 16)
    return bytes(data)


def test_mutated_logs_read_or_are_refused_by_name(tmp_path):
    rng = random.Random(20261221)
    seeds = [p.read_bytes() for p in every_log() if p.stat().st_size < 2_000_000]
    path = tmp_path / "mutated.ulg"
    deadline = time.time() + SECONDS
    tried = refused = 0
    while time.time() < deadline:
        path.write_bytes(mutate(rng.choice(seeds), rng))
        tried += 1
        try:
            log = sf.read_log(path)
        except ValueError as e:
            assert "mutated.ulg" in str(e), e
            assert "\n" not in str(e), e
            refused += 1
            continue
        t = log.t
        assert np.all(np.isfinite(t)) and t[0] == 0.0 and np.all(np.diff(t) > 0)
        assert np.allclose(np.linalg.norm(log.quaternion, axis=1), 1.0, atol=1e-6)
        summary = sf.analyse(log).summary
        assert summary["samples"] == len(log)
    assert tried > 20 and refused > 0, (tried, refused)
