"""Sweeps beyond one machine: a real Dask scheduler and workers that cannot see the client's folders,
claims that keep two sweep processes off each other's runs, shards and their merge, dask-jobqueue."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from adrrt_sumo.network.catalog import nets_dir
from adrrt_sumo.sweep.claims import Claims
from adrrt_sumo.sweep.runner import load_results
from helpers import adrrt
from test_sweeps import comparable, write_sweep


def test_claims_one_holder_at_a_time_and_stale_ones_taken_over(tmp_path):
    a = Claims(tmp_path / "claims")
    b = Claims(tmp_path / "claims")
    try:
        assert a.take("run1")
        assert not b.take("run1")  # held by a live process (this one)
        a.release("run1")
        assert b.take("run1")
        b.release("run1")
        # a claim left by a process that died on this host is taken over at once
        dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                              text=True).stdout.strip()
        (tmp_path / "claims" / "run2.claim").write_text(json.dumps(
            {"host": os.uname().nodename, "pid": int(dead), "token": "x", "since": 0}))
        assert a.take("run2")
        # one from another host is taken over only when its heartbeat stopped long ago
        other = tmp_path / "claims" / "run3.claim"
        other.write_text(json.dumps({"host": "elsewhere", "pid": 1, "token": "y", "since": 0}))
        assert not a.take("run3")
        old = time.time() - 3600
        os.utime(other, (old, old))
        assert a.take("run3")
        # release removes only our own claim
        other.write_text(json.dumps({"host": "elsewhere", "pid": 1, "token": "z", "since": 0}))
        a.release("run3")
        assert other.exists()
    finally:
        a.close()
        b.close()


def _start_sweep(args, cwd=None):
    return subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "sweep", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=cwd)


def _ran(stdout: str) -> int:
    return int(stdout.split(" run now")[0].rsplit(" ", 1)[1])


def test_two_sweeps_on_one_folder_never_run_a_run_twice(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0, 10.0), seeds=1, planners=("sumo",))
    out = tmp_path / "out"
    a = _start_sweep([str(sweep), "--out", str(out), "--workers", "1"])
    b = _start_sweep([str(sweep), "--out", str(out), "--workers", "1"])
    (oa, ea), (ob, eb) = a.communicate(timeout=600), b.communicate(timeout=600)
    assert a.returncode == 0 and b.returncode == 0, ea + eb
    assert _ran(oa) + _ran(ob) == 2, oa + ob  # each of the 2 runs ran in exactly one of the two
    df = load_results(out)
    assert len(df) == 2 and (df.status == "ok").all()
    assert not list((out / "claims").glob("*.claim"))  # every claim released


def test_shards_side_by_side_give_the_rows_of_one_sweep_and_merge(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0, 10.0), seeds=1, planners=("sumo",))
    whole = tmp_path / "whole"
    assert adrrt("sweep", str(sweep), "--out", str(whole), "--workers", "2").returncode == 0
    one = tmp_path / "one"  # both shards into one folder, at the same time
    s1 = _start_sweep([str(sweep), "--out", str(one), "--workers", "1", "--shard", "1/2"])
    s2 = _start_sweep([str(sweep), "--out", str(one), "--workers", "1", "--shard", "2/2"])
    (o1, e1), (o2, e2) = s1.communicate(timeout=600), s2.communicate(timeout=600)
    assert s1.returncode == 0 and s2.returncode == 0, e1 + e2
    assert _ran(o1) == 1 and _ran(o2) == 1 and "(shard 1/2)" in o1
    expected = comparable(load_results(whole))
    assert comparable(load_results(one)).equals(expected)
    # shards into folders of their own (a job array without a shared results folder), then merged
    for i in (1, 2):
        assert adrrt("sweep", str(sweep), "--out", str(tmp_path / f"part{i}"), "--workers", "1", "--shard",
                     f"{i}/2").returncode == 0
    merged = adrrt("merge", str(tmp_path / "part1"), str(tmp_path / "part2"), "--out", str(tmp_path / "merged"))
    assert merged.returncode == 0 and "2 row(s) merged" in merged.stdout, merged.stderr
    assert comparable(load_results(tmp_path / "merged")).equals(expected)
    assert all((tmp_path / "merged" / "runs" / rid / "summary.json").is_file()
               for rid in load_results(tmp_path / "merged").run_id)
    # a folder of another sweep is refused
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "sweep.json").write_text(json.dumps({"runs": {"a": {}}}))
    bad = adrrt("merge", str(tmp_path / "part1"), str(tmp_path / "other"), "--out", str(tmp_path / "merged2"))
    assert bad.returncode == 2 and "another sweep" in bad.stderr and "Traceback" not in bad.stderr


def test_jobqueue_builds_a_slurm_cluster_and_prints_its_job_script(tmp_path):
    pytest.importorskip("dask_jobqueue")
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",))
    config = tmp_path / "slurm.toml"
    config.write_text(textwrap.dedent("""
        jobs = 3
        cores = 2
        memory = "8GB"
        queue = "compute"
        account = "traffic-lab"
        walltime = "02:00:00"
        job_extra_directives = ["--constraint=avx2"]
    """))
    res = adrrt("sweep", str(sweep), "--jobqueue", "slurm", "--jobqueue-config", str(config), "--dry-run")
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert "3 job(s)" in out and "SLURMCluster" in out
    for directive in ("#SBATCH -p compute", "#SBATCH -A traffic-lab", "#SBATCH -t 02:00:00",
                      "#SBATCH --constraint=avx2", "#SBATCH --mem="):
        assert directive in out, out
    assert "distributed.cli.dask_worker" in out or "dask worker" in out or "dask-worker" in out
    for bad, why in ((["--jobqueue-config", str(config)], "needs --jobqueue"),
                     (["--jobqueue", "slurm", "--jobqueue-config", str(tmp_path / "none.toml")], "no such file")):
        res = adrrt("sweep", str(sweep), *bad, "--dry-run")
        assert res.returncode == 2 and why in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr
    config.write_text("jobs = 0\n")
    res = adrrt("sweep", str(sweep), "--jobqueue", "pbs", "--jobqueue-config", str(config), "--dry-run")
    assert res.returncode == 2 and "jobs must be" in res.stderr


@pytest.mark.parametrize("shard", ["0/2", "3/2", "1", "a/b", "1/0"])
def test_bad_shards(tmp_path, shard):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",))
    res = adrrt("sweep", str(sweep), "--shard", shard, "--out", str(tmp_path / "o"))
    assert res.returncode == 2 and "--shard" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o").exists()


def _can_unshare() -> bool:
    if shutil.which("unshare") is None or os.geteuid() != 0:
        return False
    return subprocess.run(["unshare", "--mount", "true"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _can_unshare(), reason="needs root and unshare(1) to hide folders from the workers")
def test_real_scheduler_and_workers_that_cannot_see_the_client_folders(tmp_path):
    """A `dask scheduler` and two `dask worker` processes, each in a mount namespace where the client's
    folder and the repository's networks are empty tmpfs mounts, in working folders of their own. A
    sweep with a relative --out gets every row back and finds every run folder at the artefact store;
    a worker killed mid-sweep costs no row."""
    pytest.importorskip("distributed")
    client_dir, store, sched = tmp_path / "client", tmp_path / "store", tmp_path / "sched"
    for d in (client_dir, store, sched):
        d.mkdir()
    write_sweep(client_dir, densities=(0.0, 10.0, 20.0), seeds=1, planners=("sumo",))
    scheduler_file = sched / "scheduler.json"
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--scheduler-file",
                               str(scheduler_file), "--port", "0", "--no-dashboard"], cwd=sched,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)]
    try:
        deadline = time.time() + 60
        while not scheduler_file.exists() and time.time() < deadline:
            time.sleep(0.2)
        address = json.loads(scheduler_file.read_text())["address"]
        hide = f"mount -t tmpfs tmpfs {client_dir} && mount -t tmpfs tmpfs {nets_dir()}"
        for i in (1, 2):
            wd = tmp_path / f"worker{i}"
            wd.mkdir()
            cmd = (f"{hide} && cd {wd} && exec {sys.executable} -m distributed.cli.dask_worker {address} "
                   f"--nthreads 1 --nworkers 1 --no-dashboard --local-directory {wd}")
            procs.append(subprocess.Popen(["unshare", "--mount", "--propagation", "private", "sh", "-c", cmd],
                                          cwd=wd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                          start_new_session=True))
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=120)
            seen = c.run(lambda p=str(client_dir), n=str(nets_dir()): (os.listdir(p), os.listdir(n), os.getcwd()))
        assert len(seen) == 2
        for listing, nets, cwd in seen.values():
            assert listing == [] and nets == [] and cwd != str(client_dir)
        client = _start_sweep(["sweep.toml", "--out", "out", "--scheduler", address, "--artifacts",
                               f"file://{store}"], cwd=client_dir)
        results = client_dir / "out" / "results"
        deadline = time.time() + 300
        while time.time() < deadline and client.poll() is None and not list(results.glob("*.parquet")):
            time.sleep(0.1)
        os.killpg(procs[2].pid, signal.SIGKILL)  # worker 2 dies with whatever it runs
        stdout, stderr = client.communicate(timeout=900)
        df = load_results(client_dir / "out")
        print("after the worker's death:", df.status.value_counts().to_dict(), list(df.failure.dropna()))
        assert len(df) == 3, stdout + stderr  # a failed row or a retried one, never a lost one
        ok = df[df.status == "ok"]
        assert len(ok) >= 2 and set(df.status) <= {"ok", "failed"}, df[["run_id", "status", "failure"]]
        assert all(f.startswith("worker lost") for f in df[df.status != "ok"].failure)
        for rid, where in zip(ok.run_id, ok.artifacts):
            assert where == str(store / rid)
            summary = json.loads((store / rid / "summary.json").read_text())
            assert summary["outcome"] == "arrived" and (store / rid / "trajectory.csv").is_file()
        assert not (client_dir / "out" / "runs").exists()  # nothing assumed to come back through a disk
        # without a store, the run folders come back with the rows
        again = _start_sweep(["sweep.toml", "--out", "back", "--scheduler", address], cwd=client_dir)
        stdout, stderr = again.communicate(timeout=900)
        assert again.returncode == 0, stdout + stderr
        back = load_results(client_dir / "back")
        assert len(back) == 3 and (back.status == "ok").all()
        assert comparable(back.drop(columns=["artifacts"])).equals(comparable(ok.drop(columns=["artifacts"]))) \
            or len(ok) < 3
        for rid, where in zip(back.run_id, back.artifacts):
            assert where == f"runs/{rid}"
            assert json.loads((client_dir / "back" / where / "summary.json").read_text())["outcome"] == "arrived"
    finally:
        for p in procs:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()


def test_logging_is_quiet_by_default_and_says_what_happens_with_v(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",))
    quiet = adrrt("sweep", str(sweep), "--out", str(tmp_path / "q"), "--workers", "1")
    assert quiet.returncode == 0 and "adrrt_sumo" not in quiet.stderr
    loud = adrrt("-v", "sweep", str(sweep), "--out", str(tmp_path / "v"), "--workers", "1")
    assert loud.returncode == 0, loud.stderr
    assert "1 runs, 1 to do, on local pool" in loud.stderr and ": started" in loud.stderr and ": ok" in loud.stderr
    run = adrrt("-v", "run", str(tmp_path / "short.toml"), "--planner", "sumo", "--out", str(tmp_path / "r"))
    assert "starting SUMO:" in run.stderr and "ego departed at" in run.stderr and "run ended at" in run.stderr
