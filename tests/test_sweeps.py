"""Sweeps through the local pool and a real local Dask cluster; resume, failures, reports, bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pandas as pd
import pytest

from adrrt_sumo.sweep.runner import TIMING_COLUMNS, load_results
from adrrt_sumo.sweep.spec import load_sweep
from helpers import adrrt

SHORT = textwrap.dedent("""
    name = "short"
    net = "arterial"
    duration_s = 120.0
    [ego]
    from = "J1_J2"
    to = "J2_E"
    depart_s = 1.0
    [traffic]
    end_s = 120.0
    [planner]
    time_budget_s = 10.0  # capped by samples only: the executors' rows are compared, on a loaded box
""")
BROKEN = textwrap.dedent("""
    name = "broken"
    net = "arterial"
    [ego]
    from = "W_J1"
    to = "J2_E"
    [[vehicles]]
    id = "teleporter"
    route = ["W_J1", "J2_E"]
""")




def write_sweep(d: Path, densities=(0.0, 20.0), seeds=2, planners=("ad-rrt-star", "sumo"), scenarios=("short",),
                file: str = "sweep.toml"):
    (d / "short.toml").write_text(SHORT)
    (d / "broken.toml").write_text(BROKEN)
    path = d / file
    path.write_text(textwrap.dedent(f"""
        name = "test-sweep"
        scenarios = {json.dumps([s + '.toml' for s in scenarios])}
        densities_veh_per_h_per_km = {json.dumps(list(densities))}
        seeds = {seeds}
        planners = {json.dumps(list(planners))}
        timeout_s = 300.0
        [overrides]
        "planner.lookahead_m" = 30.0
    """))
    return path


def comparable(df: pd.DataFrame) -> pd.DataFrame:
    cols = [c for c in df.columns if c not in TIMING_COLUMNS]
    return df[cols].sort_values("run_id").reset_index(drop=True)


def test_matrix_is_the_documented_product_in_order(tmp_path):
    spec = load_sweep(write_sweep(tmp_path))
    runs = spec.runs()
    assert len(runs) == 1 * 2 * 2 * 2
    assert [(r.density_veh_per_h_per_km, r.seed, r.planner) for r in runs[:4]] == [
        (0.0, 1, "ad-rrt-star"), (0.0, 1, "sumo"), (0.0, 2, "ad-rrt-star"), (0.0, 2, "sumo")]
    assert len({r.run_id for r in runs}) == len(runs)
    assert [r.run_id for r in load_sweep(tmp_path / "sweep.toml").runs()] == [r.run_id for r in runs]
    out = adrrt("sweep", str(tmp_path / "sweep.toml"), "--dry-run")
    assert out.returncode == 0 and len(out.stdout.splitlines()) == 1 + len(runs)


def test_small_sweep_local_pool_and_dask_give_identical_rows_and_a_report(tmp_path):
    # both variants (sumo: below); one seed: the seeds axis is tested with SUMO's driver (cheaper) elsewhere
    sweep = write_sweep(tmp_path, seeds=1, planners=("ad-rrt-star", "ad-rrt-star:paper"))
    local = adrrt("sweep", str(sweep), "--out", str(tmp_path / "local"), "--workers", "2")
    assert local.returncode == 0, local.stderr
    df_local = load_results(tmp_path / "local")
    assert len(df_local) == 4 and (df_local.status == "ok").all()
    assert set(df_local.planner) == {"ad-rrt-star", "ad-rrt-star:paper"} and df_local.arrived.all()
    assert set(df_local.planner_params[df_local.planner == "ad-rrt-star"]) == {""}
    assert set(df_local.planner_params[df_local.planner == "ad-rrt-star:paper"]) == {
        "guide=roads, guide_bias=0.0, informed=False, path_bias=0.0, prune=at_return, radius_doubling=False, "
        "goal_bias_in_region=True"}
    assert (df_local.collisions_sumo == 0).all() and (df_local.collisions_own == 0).all()
    pytest.importorskip("distributed")
    # the other executors on the runs with traffic (a run's id does not depend on the rest of its sweep)
    busy = write_sweep(tmp_path, densities=(20.0,), seeds=1, planners=("ad-rrt-star", "ad-rrt-star:paper"),
                       file="busy.toml")
    expected = comparable(df_local[df_local.density_veh_per_h_per_km == 20.0])
    assert len(expected) == 2
    dask = adrrt("sweep", str(busy), "--out", str(tmp_path / "dask"), "--dask-local", "2")
    assert dask.returncode == 0, dask.stderr
    assert "Dask" in dask.stdout
    pd.testing.assert_frame_equal(expected, comparable(load_results(tmp_path / "dask")))
    # runs forked from the warm server give the same rows as runs in fresh interpreters
    fresh = adrrt("sweep", str(busy), "--out", str(tmp_path / "fresh"), "--workers", "2",
                  env={"ADRRT_FRESH_INTERPRETER": "1"})
    assert fresh.returncode == 0, fresh.stderr
    pd.testing.assert_frame_equal(expected, comparable(load_results(tmp_path / "fresh")))
    # re-running the same sweep into the same folder skips every completed run
    again = adrrt("sweep", str(sweep), "--out", str(tmp_path / "local"), "--workers", "2")
    assert again.returncode == 0 and "4 already done, 0 run now" in again.stdout
    rep = adrrt("report", str(tmp_path / "local"), "--out", str(tmp_path / "report"))
    assert rep.returncode == 0, rep.stderr
    table = pd.read_csv(tmp_path / "report" / "summary.csv")
    assert len(table) == 4 and set(table.planner) == {"ad-rrt-star", "ad-rrt-star:paper"}
    assert (table.success_rate == 1.0).all() and (table.runs == 1).all()
    assert table.travel_time_mean_s.notna().all()
    text = (tmp_path / "report" / "report.md").read_text()
    assert "test-sweep" in text and "short.png" in text
    assert (tmp_path / "report" / "short.png").stat().st_size > 10_000


def test_killed_sweep_keeps_completed_rows_and_resumes(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=4, planners=("sumo",))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "sweep", str(sweep), "--out", str(out),
                             "--workers", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.time() + 300
    while time.time() < deadline and len(list((out / "results").glob("*.parquet"))) < 1:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    kept = load_results(out)
    assert 1 <= len(kept) < 4 and (kept.status == "ok").all()
    first = kept.set_index("run_id").finished_at.to_dict()
    resumed = adrrt("sweep", str(sweep), "--out", str(out), "--workers", "2")
    assert resumed.returncode == 0, resumed.stderr
    final = load_results(out)
    assert len(final) == 4 and (final.status == "ok").all()
    assert all(final.set_index("run_id").finished_at[k] == v for k, v in first.items())  # untouched


def test_a_run_process_killed_mid_sweep_is_a_failed_row_and_retry_completes(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=3, planners=("sumo",))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "sweep", str(sweep), "--out", str(out),
                             "--workers", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    victim = _wait_for_run_pid(out)
    os.kill(victim[1], signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 1, stderr
    df = load_results(out).set_index("run_id")
    assert len(df) == 3
    assert df.loc[victim[0], "status"] == "failed" and "signal 9" in df.loc[victim[0], "failure"]
    assert (df.drop(index=victim[0]).status == "ok").all()
    finished = df.finished_at.to_dict()
    retry = adrrt("sweep", str(sweep), "--out", str(out), "--retry-failed")
    assert retry.returncode == 0 and "2 already done, 1 run now (0 failed)" in retry.stdout
    after = load_results(out).set_index("run_id")
    assert (after.status == "ok").all()
    assert all(after.finished_at[k] == v for k, v in finished.items() if k != victim[0])


def _wait_for_run_pid(out: Path, deadline_s: float = 300):
    deadline = time.time() + deadline_s
    while time.time() < deadline:
        for pid_file in (out / "runs").glob("*/run.pid") if (out / "runs").exists() else ():
            try:
                return pid_file.parent.name, int(pid_file.read_text())
            except (OSError, ValueError):  # being written or already gone
                continue
        time.sleep(0.05)
    raise AssertionError("no run process appeared")


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads process states from /proc")
@pytest.mark.parametrize("fresh", ["0", "1"], ids=["forked", "fresh-interpreter"])
def test_runs_in_flight_die_with_a_killed_sweep_process(tmp_path, fresh):
    """Only the sweep's own process is killed (not its group): its runs in flight must not live on and
    keep writing the run folders a resumed sweep will use."""
    sweep = write_sweep(tmp_path, densities=(40.0,), seeds=1, planners=("sumo",), scenarios=("long",))
    # a run of minutes: the ego departs late, so the run is surely in flight when the sweep dies
    (tmp_path / "long.toml").write_text(SHORT.replace('name = "short"', 'name = "long"')
                                        .replace("duration_s = 120.0", "duration_s = 20000.0")
                                        .replace("depart_s = 1.0", "depart_s = 19000.0")
                                        .replace("end_s = 120.0", "end_s = 20000.0"))
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "sweep", str(sweep), "--out", str(out),
                             "--workers", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, "ADRRT_FRESH_INTERPRETER": fresh}, start_new_session=True)
    _, pid = _wait_for_run_pid(out)
    time.sleep(1.0)
    assert _alive(pid)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    deadline = time.time() + 5
    while time.time() < deadline and _alive(pid):
        time.sleep(0.1)
    still = _alive(pid)
    if still:
        os.killpg(proc.pid, signal.SIGKILL)
    assert not still, "a run outlived its sweep"
    assert not list((out / "results").glob("*.parquet"))  # nothing finished, nothing half-written


def test_a_run_over_its_time_limit_is_killed_and_a_failed_row(tmp_path):
    # AD-RRT*'s run (1.7 s here) rather than SUMO's driver's (0.4 s, which once finished inside the limit)
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("ad-rrt-star",))
    sweep.write_text(sweep.read_text().replace("timeout_s = 300.0", "timeout_s = 0.3"))
    out = tmp_path / "out"
    res = adrrt("sweep", str(sweep), "--out", str(out))
    assert res.returncode == 1, res.stderr
    row = load_results(out).iloc[0]
    assert row.status == "failed" and row.failure == "timeout after 0.3 s"
    assert not list((out / "runs").glob("*/run.pid"))  # the run's process is gone


def test_a_failing_run_is_a_failed_row_and_the_rest_complete(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",), scenarios=("short", "broken"))
    out = tmp_path / "out"
    res = adrrt("sweep", str(sweep), "--out", str(out), "--workers", "2")
    assert res.returncode == 1
    df = load_results(out).set_index("scenario")
    assert df.loc["short", "status"] == "ok"
    assert df.loc["broken", "status"] == "failed" and df.loc["broken", "failure"]
    rows = load_results(out)  # a failed row's nulls keep the flags boolean and the times timestamps
    assert str(rows.arrived.dtype) == "boolean" and list(rows[rows.arrived.fillna(False)].scenario) == ["short"]
    assert len(rows[rows.arrived == True]) == 1  # noqa: E712 - the nullable comparison users write
    assert str(rows.finished_at.dtype).startswith("datetime64")
    retry = adrrt("sweep", str(sweep), "--out", str(out), "--retry-failed")
    assert retry.returncode == 1 and "1 already done, 1 run now (1 failed)" in retry.stdout


def test_changed_sweep_is_detected(tmp_path):
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",))
    out = tmp_path / "out"
    assert adrrt("sweep", str(sweep), "--out", str(out)).returncode == 0
    write_sweep(tmp_path, densities=(5.0,), seeds=1, planners=("sumo",))
    res = adrrt("sweep", str(sweep), "--out", str(out))
    assert res.returncode == 2 and "the sweep changed" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_bad_sweep_files(tmp_path):
    (tmp_path / "short.toml").write_text(SHORT)
    cases = {
        "malformed": ("scenarios = [", "not valid TOML"),
        "unknown_scenario": ('scenarios = ["nope.toml"]\ndensities_veh_per_h_per_km = [1.0]\n', "'nope.toml'"),
        "unknown_planner": ('scenarios = ["short.toml"]\ndensities_veh_per_h_per_km = [1.0]\nplanners = ["fast"]\n',
                            "'fast'"),
        "empty_densities": ('scenarios = ["short.toml"]\ndensities_veh_per_h_per_km = []\n', "densities"),
    }
    for name, (text, culprit) in cases.items():
        path = tmp_path / f"{name}.toml"
        path.write_text(text)
        res = adrrt("sweep", str(path), "--out", str(tmp_path / f"o_{name}"))
        lines = res.stderr.strip().splitlines()
        assert res.returncode == 2 and len(lines) == 1 and culprit in lines[0], (name, res.stderr)
        assert "Traceback" not in res.stderr


def test_results_folder_reads_as_one_parquet_dataset(tmp_path):
    """A failed run (no summary) and runs with and without a TTC share one schema, so pandas reads the
    folder directly, not only through load_results."""
    sweep = write_sweep(tmp_path, densities=(0.0,), seeds=1, planners=("sumo",), scenarios=("short", "broken"))
    out = tmp_path / "out"
    assert adrrt("sweep", str(sweep), "--out", str(out), "--workers", "2").returncode == 1
    direct = pd.read_parquet(out / "results").sort_values("run_id").reset_index(drop=True)
    loaded = load_results(out).sort_values("run_id").reset_index(drop=True)
    assert len(direct) == 2 and list(direct.columns) == list(loaded.columns)
    assert direct.min_ttc_s.dtype.kind == "f" and direct.travel_time_s.dtype.kind == "f"
    assert sorted(direct.status) == ["failed", "ok"]
    # the software that made each row, one column per package
    import importlib.metadata as md

    assert (direct.version_numba == md.version("numba")).all()
    assert (direct.version_eclipse_sumo == md.version("eclipse-sumo")).all()


def test_penetration_sweep_over_shares_and_its_report(tmp_path):
    """The shares axis on the grid through the local pool, SUMO's driver on the same chosen vehicles as
    the control group, and the report's traffic metrics against the share. (That the pool and a real
    local Dask cluster give the same rows is the small sweep's test above: a fleet run is launched the
    same way; this one ran it through both too until CI's time had to be trimmed.)"""
    root = Path(__file__).resolve().parents[1]
    sweep = tmp_path / "penetration.toml"
    sweep.write_text(textwrap.dedent(f"""
        name = "tiny-penetration"
        scenarios = [{json.dumps(str(root / "scenarios" / "grid_penetration.toml"))}]
        shares = [0.0, 0.25]
        seeds = 1
        planners = ["ad-rrt-star", "sumo"]
        timeout_s = 600.0
        [overrides]
        "traffic.end_s" = 40.0
        # plans capped by samples only: a plan that meets its 50 ms ceiling on a loaded machine (the suite runs
        # on both cores) changes the run, and the two executors' rows must be equal
        "planner.time_budget_s" = 10.0
    """))
    local = adrrt("sweep", str(sweep), "--out", str(tmp_path / "local"), "--workers", "2")
    assert local.returncode == 0, local.stderr
    df = load_results(tmp_path / "local")
    assert len(df) == 4 and (df.status == "ok").all() and set(df.kind) == {"fleet"}
    assert (df.outcome == "arrived").all() and (df.collisions == 0).all() and (df.vehicles_unfinished == 0).all()
    by = df.set_index(["share", "planner"])
    assert by.loc[(0.0, "ad-rrt-star"), "automated"] == by.loc[(0.0, "sumo"), "automated"] == 0
    for col in ("delay_mean_s", "travel_time_mean_s", "vehicles_arrived", "ssm_conflicts"):  # both: SUMO alone
        assert by.loc[(0.0, "ad-rrt-star"), col] == by.loc[(0.0, "sumo"), col]
    assert by.loc[(0.25, "ad-rrt-star"), "automated"] == by.loc[(0.25, "sumo"), "automated"] >= 1
    assert by.loc[(0.25, "ad-rrt-star"), "av_replans"] > 0 and by.loc[(0.25, "sumo"), "av_replans"] == 0
    rep = adrrt("report", str(tmp_path / "local"), "--out", str(tmp_path / "report"))
    assert rep.returncode == 0, rep.stderr
    table = pd.read_csv(tmp_path / "report" / "penetration.csv")
    assert len(table) == 4 and set(table.share) == {0.0, 0.25} and (table.all_arrived_rate == 1.0).all()
    assert table.delay_mean_s.notna().all() and not (tmp_path / "report" / "summary.csv").exists()
    assert "share of automated vehicles" in (tmp_path / "report" / "report.md").read_text()
    assert (tmp_path / "report" / "grid-penetration-penetration.png").stat().st_size > 10_000
