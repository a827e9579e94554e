"""Writes reference.json: what pyulog (PX4's own Python ULog reader, pip package `pyulog`)
reads from each ULog here, for tests/log.rs to compare stereoflight's reader against.

    pip install pyulog==1.3.0 && python3 make_reference.py

For each file: the vehicle_attitude instance 0 sample count, the first and last timestamps (µs)
and quaternions (float32 values, written exactly), the vehicle_angular_velocity count and first
sample, the instances of vehicle_attitude, and the dropouts.
"""

import glob
import json
import os

from pyulog import ULog

HERE = os.path.dirname(os.path.abspath(__file__))
reference = {}
for path in sorted(glob.glob(os.path.join(HERE, "*", "*.ulg"))):
    u = ULog(path)
    att = u.get_dataset("vehicle_attitude", 0).data
    rates = u.get_dataset("vehicle_angular_velocity", 0).data
    q = lambda i: [float(att[f"q[{k}]"][i]) for k in range(4)]
    reference[os.path.relpath(path, HERE)] = {
        "attitude_samples": len(att["timestamp"]),
        "first_timestamp_us": int(att["timestamp"][0]),
        "last_timestamp_us": int(att["timestamp"][-1]),
        "first_q": q(0),
        "last_q": q(-1),
        "rate_samples": len(rates["timestamp"]),
        "first_rate_timestamp_us": int(rates["timestamp"][0]),
        "first_rate": [float(rates[f"xyz[{k}]"][0]) for k in range(3)],
        "attitude_instances": sorted(d.multi_id for d in u.data_list if d.name == "vehicle_attitude"),
        "dropouts": [[int(d.timestamp), int(d.duration)] for d in u.dropouts],
    }
with open(os.path.join(HERE, "reference.json"), "w") as f:
    json.dump(reference, f, indent=1)
    f.write("\n")
print(json.dumps(reference, indent=1))
