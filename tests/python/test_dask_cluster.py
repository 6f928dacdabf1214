"""The sweeps on a real Dask cluster on loopback: `dask scheduler` and two `dask worker` processes
on 127.0.0.1, `python -m studies --scheduler tcp://...`, results equal to the LocalCluster run."""

import json
import os
import pathlib
import pickle
import signal
import subprocess
import sys
import time

import pytest

pytest.importorskip("dask.distributed")
pd = pytest.importorskip("pandas")

REPO = pathlib.Path(__file__).resolve().parents[2]
BIN = pathlib.Path(sys.executable).parent


def dask_command(*args):
    """`dask scheduler` / `dask worker` (dask >= 2026.6; SPEC §9) from this interpreter's venv."""
    exe = BIN / "dask"
    return [str(exe) if exe.exists() else "dask", *args]


def stop(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)        # the process group this test started
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)


@pytest.fixture
def cluster(tmp_path):
    sched_file = tmp_path / "scheduler.json"
    procs = []
    log = open(tmp_path / "dask.log", "w")
    try:
        procs.append(subprocess.Popen(dask_command("scheduler", "--host", "127.0.0.1", "--port", "0",
                                                   "--no-dashboard", "--scheduler-file", str(sched_file)),
                                      stdout=log, stderr=subprocess.STDOUT, start_new_session=True))
        deadline = time.monotonic() + 60
        while not sched_file.exists() or not sched_file.read_text().strip():
            assert procs[0].poll() is None, (tmp_path / "dask.log").read_text()
            assert time.monotonic() < deadline, "the scheduler did not start within 60 s"
            time.sleep(0.2)
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for i in range(2):
            procs.append(subprocess.Popen(dask_command("worker", "--scheduler-file", str(sched_file),
                                                       "--host", "127.0.0.1", "--nthreads", "1",
                                                       "--nworkers", "1", "--no-dashboard", "--name", f"w{i}"),
                                          stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                          ))
        from dask.distributed import Client
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=90)
            workers = client.scheduler_info()["workers"]
            assert len(workers) == 2 and all(w.startswith("tcp://127.0.0.1:") for w in workers)
        yield address
    finally:
        for proc in reversed(procs):
            stop(proc)
        log.close()


def run_studies(out, *extra):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.run([sys.executable, "-m", "studies", "--only", "part2", "--out", str(out),
                           "--no-progress", "--no-cache", *extra],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def test_sweep_on_a_loopback_cluster_equals_the_local_cluster(cluster, tmp_path, fmu_path):
    remote = run_studies(tmp_path / "remote", "--scheduler", cluster, "--fmu", str(fmu_path))
    assert f"on {cluster}" in remote.stdout
    assert "(165 cases run, 0 from the cache)" in remote.stdout, remote.stdout
    run_studies(tmp_path / "local", "--fmu", str(fmu_path))
    # every result table, case by case (same cache keys: case + FMU digest)
    remote_cases = sorted((tmp_path / "remote" / "cache").rglob("*.pkl"))
    local_cases = sorted((tmp_path / "local" / "cache").rglob("*.pkl"))
    assert len(remote_cases) == 165
    assert [p.relative_to(tmp_path / "remote") for p in remote_cases] == \
        [p.relative_to(tmp_path / "local") for p in local_cases]
    for a, b in zip(remote_cases, local_cases):
        fa, fb = pickle.loads(a.read_bytes()), pickle.loads(b.read_bytes())
        pd.testing.assert_frame_equal(fa, fb, check_exact=True)
    # and the tables the report shows
    for name in ("table2.csv", "p2q2_circle_eps2_0.0.csv", "p2q2_circle_eps2_-0.03.csv"):
        ta = pd.read_csv(tmp_path / "remote" / "tables" / name)
        tb = pd.read_csv(tmp_path / "local" / "tables" / name)
        pd.testing.assert_frame_equal(ta, tb, check_exact=True)
