"""The Python package's speed, beside SciPy and the command line in the same run.

    cargo xtask bench-python        (the release wheel, installed into target/tools/python)

Prints, each the median of several runs:

1. 10⁶ random quaternions to all three charts and every chart's digits lost
   (``Attitude.from_quat(q).every_chart()``) against SciPy's ``Rotation.from_quat(q)
   .as_euler("ZYX")`` on the same array: the ratio must be ≤ 1.0;
2. ``analyse(read_log(F))`` of a one-hour 250 Hz PX4 log (written once to the temporary folder)
   against ``stereoflight log F`` (the release binary): the ratio must be ≤ 1.2;
3. ``analyse_logs`` of a fleet on two workers against one: the speed-up must be ≥ 1.7.

``--quick`` runs each once on small inputs (the suite's check that the script works).
Exit status 1 if a target is missed on a full run.
"""

import argparse
import os
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial.transform import Rotation

import stereoflight as sf

RATE_HZ = 250


def median_seconds(runs, *bodies):
    """The median time of each body, over ``runs`` rounds that run each once in turn, so that a
    change in the machine's speed (a VM's host taking a share) falls on all of them alike."""
    times = [[] for _ in bodies]
    for _ in range(runs):
        for body, kept in zip(bodies, times):
            start = time.perf_counter()
            body()
            kept.append(time.perf_counter() - start)
    medians = [sorted(t)[len(t) // 2] for t in times]
    return medians[0] if len(bodies) == 1 else medians


def message(kind, payload):
    return struct.pack("<HB", len(payload), ord(kind)) + payload


def write_ulog(path, seconds):
    """A ULog of PX4's vehicle_attitude and vehicle_angular_velocity at 250 Hz: continuous loops
    with a wandering roll and yaw (the flight of ``benches/log.rs``), its attitudes integrated
    by the package's own quaternion scheme."""
    n = seconds * RATE_HZ
    dt = 1.0 / RATE_HZ
    t = np.arange(n) * dt
    rates = np.column_stack([0.3 * np.sin(0.2 * t), 0.5 + 0.1 * np.sin(0.05 * t), 0.1 * np.cos(0.1 * t)])
    q = sf.integrate(sf.Attitude.from_euler([0, 0, 0]), rates[:-1], dt, scheme="quaternion").attitude.as_quat()
    micros = 1_000_000 + np.arange(n, dtype=np.uint64) * 1_000_000 // RATE_HZ
    head = b"ULog\x01\x12\x35\x01" + struct.pack("<Q", 0)
    head += message("B", bytes(40))
    head += message("F", b"vehicle_attitude:uint64_t timestamp;uint64_t timestamp_sample;float[4] q;float[4] delta_q_reset;uint8_t quat_reset_counter;")
    head += message("F", b"vehicle_angular_velocity:uint64_t timestamp;uint64_t timestamp_sample;float[3] xyz;")
    head += message("A", b"\x00\x00\x00vehicle_attitude")
    head += message("A", b"\x00\x01\x00vehicle_angular_velocity")
    attitude = np.dtype([("size", "<u2"), ("kind", "u1"), ("msg_id", "<u2"), ("ts", "<u8"), ("ts2", "<u8"), ("q", "<f4", 4), ("pad", "u1", 17)])
    angular = np.dtype([("size", "<u2"), ("kind", "u1"), ("msg_id", "<u2"), ("ts", "<u8"), ("ts2", "<u8"), ("xyz", "<f4", 3)])
    record = np.dtype([("a", attitude), ("w", angular)])
    records = np.zeros(n, dtype=record)
    records["a"]["size"] = attitude.itemsize - 3
    records["a"]["kind"] = ord("D")
    records["a"]["msg_id"] = 0
    records["a"]["ts"] = records["a"]["ts2"] = micros
    records["a"]["q"] = q
    records["w"]["size"] = angular.itemsize - 3
    records["w"]["kind"] = ord("D")
    records["w"]["msg_id"] = 1
    records["w"]["ts"] = records["w"]["ts2"] = micros
    records["w"]["xyz"] = rates
    with open(path, "wb") as f:
        f.write(head)
        f.write(records.tobytes())


def bench_log(seconds):
    """The path of the bench's log of ``seconds``, written to the temporary folder once."""
    path = os.path.join(tempfile.gettempdir(), f"stereoflight-bench-python-{seconds}s-250hz.ulg")
    if not os.path.exists(path):
        write_ulog(path, seconds)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="once each, on small inputs")
    parser.add_argument("--cli", default=os.environ.get("STEREOFLIGHT_BIN", "target/release/stereoflight"))
    args = parser.parse_args()
    quick = args.quick
    runs = 1 if quick else 5
    missed = []

    n = 10_000 if quick else 1_000_000
    q = Rotation.random(n, random_state=1).as_quat()
    ours, theirs = median_seconds(
        runs,
        lambda: sf.Attitude.from_quat(q, scalar_first=False).every_chart(),
        lambda: Rotation.from_quat(q).as_euler("ZYX"),
    )
    ratio = ours / theirs
    print(f"charts: {n} quaternions → Euler, nadir, zenith and digits lost: {ours * 1e3:.1f} ms; "
          f"SciPy from_quat + as_euler('ZYX'): {theirs * 1e3:.1f} ms; ratio {ratio:.2f} (target ≤ 1.0)")
    if ratio > 1.0:
        missed.append("charts")

    seconds = 60 if quick else 3600
    path = bench_log(seconds)
    size = os.path.getsize(path) / 1e6
    cli, py = median_seconds(
        runs,
        lambda: subprocess.run([args.cli, "log", path], check=True, capture_output=True),
        lambda: sf.analyse(sf.read_log(path)),
    )
    ratio = py / cli
    print(f"analyse: {seconds} s at {RATE_HZ} Hz ({size:.0f} MB): Python {py:.2f} s; "
          f"`stereoflight log` {cli:.2f} s; ratio {ratio:.2f} (target ≤ 1.2)")
    if ratio > 1.2:
        missed.append("analyse")

    fleet_seconds = 30 if quick else 300
    fleet = [bench_log(fleet_seconds)] * (4 if quick else 16)
    one, two = median_seconds(
        runs,
        lambda: sf.analyse_logs(fleet, workers=1),
        lambda: sf.analyse_logs(fleet, workers=2),
    )
    speedup = one / two
    print(f"analyse_logs: {len(fleet)} logs of {fleet_seconds} s: 1 worker {one:.2f} s; "
          f"2 workers {two:.2f} s; speed-up {speedup:.2f} (target ≥ 1.7 on 2 cores; this machine has {os.cpu_count()})")
    if speedup < 1.7:
        missed.append("analyse_logs")

    if missed and not quick:
        print("missed: " + ", ".join(missed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
