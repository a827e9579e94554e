"""``analyse_logs``: every log of a fleet summed up in a row, the same on one thread, on every
core and on a Dask cluster, and each row the analysis of that log alone."""

import pickle

import numpy as np
import pytest

import stereoflight as sf
from conftest import every_log

PATHS = [str(p) for p in every_log()]


def test_rows_are_the_analysis_of_each_log():
    rows = sf.analyse_logs(PATHS, workers=1)
    assert [r["path"] for r in rows] == PATHS
    for row, path in zip(rows, PATHS):
        summary = sf.analyse(path).summary
        assert row["error"] is None, row
        assert row["samples"] == summary["samples"]
        assert row["duration_s"] == summary["duration_s"]
        assert row["time_beyond_threshold_s"] == summary["time_beyond_threshold_s"]
        assert row["vertical_passages"] == summary["vertical_passages"]
        assert row["switches"] == summary["switches"]
        assert row["worst_digits_lost"] == summary["worst_euler"]["digits_lost"]
        for drift in summary["drift"]:
            key = drift["scheme"].replace("-", "_")
            assert row[f"drift_{key}_final_rad"] == drift["final_rad"]
            assert row[f"drift_{key}_max_rad"] == drift["max_rad"]


def test_threads_give_the_serial_rows_in_order():
    fleet = PATHS * 4
    assert sf.analyse_logs(fleet, workers=3) == sf.analyse_logs(fleet, workers=1) == sf.analyse_logs(fleet)


def test_the_function_travels_by_pickle():
    assert pickle.loads(pickle.dumps(sf.analyse_logs)) is sf.analyse_logs


def test_a_dask_cluster_of_two_workers_gives_the_serial_rows():
    distributed = pytest.importorskip("distributed")
    serial = sf.analyse_logs(PATHS, workers=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            batches = [PATHS[i::2] for i in range(2)]
            parts = client.gather(client.map(sf.analyse_logs, batches))
            # The workers are other processes: each row came back by pickle from one of them.
            workers = client.run(lambda: __import__("os").getpid())
    assert len(workers) == 2
    by_path = {row["path"]: row for part in parts for row in part}
    assert [by_path[p] for p in PATHS] == serial
    assert np.isfinite([r["duration_s"] for r in serial]).all()
