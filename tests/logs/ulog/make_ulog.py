"""Writes loop-250hz.ulg: a PX4 ULog of the Extra 300's inside loop, as PX4 would log it.

    stereoflight simulate loop-250hz.toml --out loop-250hz.csv
    python3 make_ulog.py loop-250hz.csv loop-250hz.ulg
    python3 -c "import pyulog; pyulog.ULog('loop-250hz.ulg')"   # an independent reader

The writer follows the published ULog format (docs.px4.io, "ULog File Format", version 1):
the 16-byte header (magic "ULog" 0x01 0x12 0x35, version 1, start time in µs), the flag bits
message 'B', formats 'F', an info message 'I', then subscriptions 'A' and data 'D', with a
dropout 'O', a logged string 'L' and a sync 'S' message in the data section. Field types and
names are PX4's own (uORB msg/VehicleAttitude.msg, VehicleAngularVelocity.msg,
VehicleLocalPosition.msg trimmed to the fields used, AirspeedValidated.msg): quaternions and
rates as float32, timestamps as uint64 µs since boot. As PX4 does, the padding a struct would
have at its end is neither declared nor written.

To exercise a reader's handling of what real logs contain, it also writes:
- a second vehicle_attitude instance (multi_id 1), rotated 90° in yaw, which must be ignored;
- one dropout of 12 ms, and a gap of 25 attitude samples (0.1 s) around it.
"""

import csv
import struct
import sys

BOOT_US = 5_000_000  # the flight starts 5 s after boot


def message(kind, payload):
    return struct.pack("<HB", len(payload), ord(kind)) + payload


def fmt(text):
    return message("F", text.encode())


def main(csv_path, out_path):
    rows = list(csv.DictReader(open(csv_path)))
    formats = {
        "vehicle_attitude": "uint64_t timestamp;uint64_t timestamp_sample;float[4] q;"
        "float[4] delta_q_reset;uint8_t quat_reset_counter;",
        "vehicle_angular_velocity": "uint64_t timestamp;uint64_t timestamp_sample;float[3] xyz;",
        "vehicle_local_position": "uint64_t timestamp;float x;float y;float z;float ref_alt;"
        "bool xy_valid;bool z_valid;",
        "airspeed_validated": "uint64_t timestamp;float indicated_airspeed_m_s;"
        "float true_airspeed_m_s;",
    }
    out = bytearray()
    out += b"ULog\x01\x12\x35" + bytes([1]) + struct.pack("<Q", BOOT_US)
    out += message("B", bytes(8) + bytes(8) + struct.pack("<QQQ", 0, 0, 0))
    for name, fields in formats.items():
        out += fmt(f"{name}:{fields}")
    key = b"char[13] sys_name"
    out += message("I", bytes([len(key)]) + key + b"stereoflight\x00")
    ids = {
        ("vehicle_attitude", 0): 0,
        ("vehicle_attitude", 1): 1,
        ("vehicle_angular_velocity", 0): 2,
        ("vehicle_local_position", 0): 3,
        ("airspeed_validated", 0): 4,
    }
    for (name, multi_id), msg_id in ids.items():
        out += message("A", struct.pack("<BH", multi_id, msg_id) + name.encode())
    out += message("L", struct.pack("<BQ", ord("6"), BOOT_US) + b"stereoflight: loop sample")
    gap = range(1000, 1025)
    for i, r in enumerate(rows):
        t = BOOT_US + round(float(r["t"]) * 1e6)
        q = [float(r[k]) for k in ("qw", "qx", "qy", "qz")]
        if i == gap.start:
            out += message("O", struct.pack("<H", 12))
        if i not in gap:
            out += message(
                "D",
                struct.pack("<H", ids[("vehicle_attitude", 0)])
                + struct.pack("<QQ4f4fB", t, t, *q, 0, 0, 0, 0, 0),
            )
        if i % 50 == 0:
            # Instance 1: the same attitude turned 90° in yaw (w, x, y, z) ⊗ (c, 0, 0, s).
            c = s = 0.5 ** 0.5
            w, x, y, z = q
            turned = (w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s)
            out += message(
                "D",
                struct.pack("<H", ids[("vehicle_attitude", 1)])
                + struct.pack("<QQ4f4fB", t, t, *turned, 0, 0, 0, 0, 0),
            )
        rates = [float(r[k]) for k in ("p", "q", "r")]
        out += message(
            "D",
            struct.pack("<H", ids[("vehicle_angular_velocity", 0)])
            + struct.pack("<QQ3f", t, t, *rates),
        )
        if i % 5 == 0:
            north, east, down = (float(r[k]) for k in ("north_m", "east_m", "down_m"))
            out += message(
                "D",
                struct.pack("<H", ids[("vehicle_local_position", 0)])
                + struct.pack("<Q4f??", t, north, east, down, 0.0, True, True),
            )
            out += message(
                "D",
                struct.pack("<H", ids[("airspeed_validated", 0)])
                + struct.pack("<Q2f", t, float(r["airspeed"]), float(r["airspeed"])),
            )
        if i % 1000 == 0:
            out += message("S", bytes([0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12]))
    with open(out_path, "wb") as f:
        f.write(out)
    print(f"wrote {out_path}: {len(out)} bytes, {len(rows) - len(gap)} vehicle_attitude samples")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
