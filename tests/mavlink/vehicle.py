"""A MAVLink vehicle for the live tests, made with pymavlink (the MAVLink project's Python
library), flying the samples of a flight that `stereoflight log FILE --out F.json` wrote.

It sends, per attitude sample: ATTITUDE_QUATERNION (float32 q and rates, repr_offset_q),
ATTITUDE (roll, pitch, yaw from the same quaternion), LOCAL_POSITION_NED, GLOBAL_POSITION_INT
and VFR_HUD; and a HEARTBEAT once a second of flight time. time_boot_ms is the sample's time in
whole milliseconds (from --boot-ms). --sent writes what went out as a stereoflight CSV
(t = (ms - first ms) / 1000, the float32 values as exact decimals), so a test can compare the
receiver's samples to the bit.

    vehicle.py --samples F.json --to udpout:127.0.0.1:14550 [--speed 4] [--sent sent.csv]
    vehicle.py --samples F.json --to tcpin:127.0.0.1:5760   (waits for one connection)

--hostile KIND sends a damaged stream instead (garbage, bad-crc, truncated, unknown-id,
zero-quaternion, backwards, flood, text is for WebSockets and not here). --listen-for S
afterwards reads the link for S seconds and prints how many bytes came back (a read-only
receiver sends none).
"""

import argparse
import json
import math
import os
import random
import struct
import sys
import time

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def euler_of(q):
    w, x, y, z = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--samples", required=True)
    p.add_argument("--to", required=True)
    p.add_argument("--speed", type=float, default=1.0)
    p.add_argument("--rate", type=float, default=0.0, help="resample to this many Hz (0: as logged)")
    p.add_argument("--sent")
    p.add_argument("--system", type=int, default=1)
    p.add_argument("--type", type=int, default=1, help="MAV_TYPE (1 fixed wing, 20 tailsitter)")
    p.add_argument("--offset", default="0,0,0,0", help="repr_offset_q w,x,y,z")
    p.add_argument("--boot-ms", type=int, default=120000)
    p.add_argument("--no-euler", action="store_true")
    p.add_argument("--hostile", default="")
    p.add_argument("--stop-after", type=float, default=0.0, help="stop sending after this much flight time")
    p.add_argument("--listen-for", type=float, default=0.0)
    p.add_argument("--mavlink1", action="store_true")
    args = p.parse_args()

    samples = json.load(open(args.samples))["samples"]
    conn = mavutil.mavlink_connection(args.to, source_system=args.system, source_component=1)
    if args.mavlink1:
        conn.mav.WIRE_PROTOCOL_VERSION = "1.0"
    if args.to.startswith("tcpin:"):
        # pymavlink's TCP server writes only once a client has connected; recv accepts it.
        deadline = time.time() + 30
        while getattr(conn, "port", None) is None:
            conn.recv_msg()
            if time.time() > deadline:
                sys.exit("no client connected")
            time.sleep(0.02)

    offset = [float(c) for c in args.offset.split(",")]
    mav = conn.mav
    sent = open(args.sent, "w") if args.sent else None
    if sent:
        sent.write("t,qw,qx,qy,qz,p,q,r\n")
    first_ms = None
    last_heartbeat = -1.0
    start = time.monotonic()
    t0 = samples[0]["t"]
    hostile = args.hostile

    def raw(data):
        # Bytes on the link as they are: the damaged streams.
        if hasattr(conn, "write"):
            conn.write(data)

    for i, s in enumerate(samples):
        t = s["t"] - t0
        if args.stop_after and t > args.stop_after:
            break
        # Pace: flight time / speed.
        due = start + t / args.speed
        wait = due - time.monotonic()
        if wait > 0:
            time.sleep(wait)
        ms = args.boot_ms + int(round(t * 1000))
        if hostile == "backwards" and 100 <= i < 110:
            ms -= 5000
        if t - last_heartbeat >= 1.0 or i == 0:
            last_heartbeat = t
            mav.heartbeat_send(args.type, mavutil.mavlink.MAV_AUTOPILOT_PX4, 0, 0, 4)
        q = [f32(c) for c in s["quaternion"]]
        rates = [f32(c) for c in (s.get("rates") or [0.0, 0.0, 0.0])]
        if hostile == "zero-quaternion" and i % 50 == 7:
            q = [0.0, 0.0, 0.0, 0.0]
        copies = 10 if hostile == "flood" else 1
        for _ in range(copies):
            mav.attitude_quaternion_send(ms, q[0], q[1], q[2], q[3], rates[0], rates[1], rates[2], offset)
        if not args.no_euler:
            roll, pitch, yaw = euler_of(q)
            mav.attitude_send(ms, roll, pitch, yaw, rates[0], rates[1], rates[2])
        mav.local_position_ned_send(ms, 0.0, 0.0, -100.0, 0.0, 0.0, 0.0)
        mav.global_position_int_send(ms, 0, 0, 1500000, 100000, 0, 0, 0, 0)
        mav.vfr_hud_send(60.0, 60.0, 0, 50, 1500.0, 0.0)
        if hostile == "garbage" and i % 20 == 3:
            raw(bytes(random.getrandbits(8) for _ in range(37)).replace(b"\xfd", b"\x00").replace(b"\xfe", b"\x00"))
        if hostile == "bad-crc" and i % 20 == 5:
            frame = bytearray(mav.attitude_quaternion_encode(ms, 1, 0, 0, 0, 0, 0, 0, offset).pack(mav))
            frame[-1] ^= 0xFF
            raw(bytes(frame))
        if hostile == "truncated" and i % 20 == 9:
            frame = mav.attitude_quaternion_encode(ms, 1, 0, 0, 0, 0, 0, 0, offset).pack(mav)
            raw(frame[: len(frame) // 2])
        if hostile == "unknown-id" and i % 20 == 11:
            # A well-formed MAVLink 2 frame of message id 0xABCDE, which no dialect defines.
            payload = b"\x01\x02\x03\x04"
            header = struct.pack("<BBBBBBBHB", 0xFD, len(payload), 0, 0, 0, args.system, 1, 0xBCDE, 0x0A)
            raw(header + payload + b"\x00\x00")
        if first_ms is None:
            first_ms = ms
        if sent and not (hostile == "zero-quaternion" and i % 50 == 7):
            sent.write(",".join(repr(v) for v in [(ms - first_ms) / 1000] + q + rates) + "\n")
    if sent:
        sent.close()
    if args.listen_for:
        got = 0
        end = time.time() + args.listen_for
        while time.time() < end:
            m = conn.recv_msg()
            if m is not None:
                got += 1
            time.sleep(0.01)
        print(json.dumps({"messages_received": got}))
    conn.close()


if __name__ == "__main__":
    main()
