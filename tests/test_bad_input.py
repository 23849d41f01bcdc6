"""What a tester found: wrong results on extreme input, paths printed rounded, sweep integrity, names that
escape their folder, and a table of bad inputs per command (exit 2, one line, no traceback, nothing
written)."""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
import shapely

from adrrt_sumo.errors import InvalidProblem, InvalidRequest, ScenarioError
from adrrt_sumo.metrics.recorder import RunRecorder
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.planner.api import PLANNERS, plan
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planning_problem import load_problem, problem_from_dict
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.scenario import EgoSpec, PlannerSpec, Scenario, load_scenario
from adrrt_sumo.sweep.spec import SweepError, load_sweep
from helpers import adrrt

ROOT = Path(__file__).resolve().parents[1]
REPRO = ROOT / "tests" / "data"  # rand169.json: a copy of shared/repro's
BOX = [[40, 40], [60, 40], [60, 60], [40, 60]]


def one_line_exit_2(res, culprit: str) -> None:
    assert res.returncode == 2, (res.returncode, res.stdout[-500:], res.stderr[-2000:])
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert culprit in lines[0], (culprit, lines[0])


def exact_check(problem, path) -> bool:
    line = shapely.LineString(np.asarray(path, dtype=float))
    return shapely.covers(problem.space, line) and not any(shapely.intersects(line, g) for g in problem.grown_obstacles)


# wrong results ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("bounds,match", [
    ([0, 0, 1e308, 1e308], "too far from the origin"),
    ([0, 0, 1e155, 1e155], "too far from the origin"),
    ([0, 0, 1e7, 1e7], "at most 1e\\+06 m a side"),
    ([0, 0, 1e12, 1e-3], "too far from the origin"),
    ([0, 0, 2e6, 1e-3], "at most 1e\\+06 m a side"),
])
def test_bounds_the_checker_cannot_represent_are_refused(bounds, match):
    with pytest.raises(InvalidProblem, match=match):
        problem_from_dict({"bounds": bounds, "start": [5, 5e-4], "goal": [95, 5e-4], "obstacles": [BOX]})
    with pytest.raises(InvalidProblem):
        PolygonCollisionChecker(bounds, [shapely.Polygon(BOX)])


def test_a_long_thin_map_gets_a_bounded_grid_and_exact_checks():
    checker = PolygonCollisionChecker((0, 0, 1e6, 10.0), [shapely.box(400, 0, 600, 10)])
    ncx, ncy = checker.kernel_data().grid[1:]
    assert ncx * ncy <= 2000 * 2000
    assert not checker.motion_valid(np.array([10.0, 5.0]), np.array([9e5, 5.0]))
    assert checker.motion_valid(np.array([10.0, 5.0]), np.array([390.0, 5.0]))


def test_a_huge_map_no_longer_turns_collision_checking_off():
    problem = problem_from_dict({"bounds": [0, 0, 1e6, 1e6], "start": [5, 5], "goal": [95, 95],
                                 "obstacles": [BOX]})
    result = plan(problem, "rrt-star", termination=Termination(time_budget_s=30, max_samples=3000), seed=1)
    assert not result.solved or exact_check(problem, result.path)


def test_printed_paths_pass_the_same_exact_check():
    problem = load_problem(REPRO / "rand169.json")
    result = plan(problem, "ad-rrt-star", seed=169, smooth=True,
                  termination=Termination(time_budget_s=30, max_samples=15000))
    assert result.solved and exact_check(problem, result.path)
    printed = json.loads(json.dumps(result.to_dict()))
    assert printed["path"] == result.path.tolist()
    assert exact_check(problem, printed["path"])
    assert exact_check(problem, printed["smoothed_path"])


PAPER_SCENARIOS = sorted((ROOT / "scenarios" / "paper").glob("S*.json"))


@pytest.mark.parametrize("planner", ["rrt-star", "ad-rrt-star --variant ours", "ad-rrt-star --variant paper",
                                     "ad-rrt-star:paper"])
def test_plan_json_every_planner_and_variant_on_every_paper_scenario(planner, capsys, tmp_path):
    """The printed path of each planner and variant passes the exact check on S1-S6 and S100 (in-process,
    the CLI's own entry point: seven runs per planner); S6's run also draws its plot."""
    from adrrt_sumo.cli import main

    assert len(PAPER_SCENARIOS) == 7
    for path in PAPER_SCENARIOS:
        plot = ["--plot", str(tmp_path / "s6.png")] if path.stem == "S6" else []
        code = main(["plan", str(path), "--planner", *planner.split(), "--json", "--samples-after-first", "500",
                     "--time-budget", "60", *plot])
        out = capsys.readouterr().out
        assert code == 0, (path.name, out)
        data = json.loads(out)
        assert data["status"] == "solved" and data["stopped_by"] == "samples_after_first", path.name
        assert exact_check(load_problem(path), data["path"]), (path.name, planner)
        if plot:
            assert (tmp_path / "s6.png").stat().st_size > 20_000
        assert data["driver"] == ("ad-rrt-star:paper" if "paper" in planner else planner.split()[0])
        if "paper" in planner:
            assert data["params"]["prune"] == "at_return" and data["params"]["guide"] == "roads"
        elif planner.startswith("ad-rrt-star"):
            assert data["params"]["prune"] == "every_improvement" and data["guide_source"].startswith("obstacles")


@pytest.mark.parametrize("args, message", [
    (["--planner", "rrt-star", "--variant", "paper"], "apply to ad-rrt-star only"),
    (["--variant", "fast"], "invalid choice"),
    (["--param", "guide_bias=2"], "guide_bias must be a share between 0 and 1, got 2"),
    (["--param", "no_such=1"], "unknown AD-RRT* parameter(s) no_such"),
    (["--param", "prune=sometimes"], "prune must be"),
    (["--planner", "ad-rrt-star:fast"], "unknown AD-RRT* variant 'fast'"),
    (["--planner", "rrt-star:paper"], "unknown planner 'rrt-star:paper'"),
    (["--planner", "ad-rrt-star:paper", "--variant", "ours"], "disagree"),
])
def test_plan_bad_variant_or_parameter_is_one_line_exit_2(args, message):
    res = adrrt("plan", str(ROOT / "scenarios" / "paper" / "S1.json"), *args)
    assert res.returncode == 2, res
    assert message in res.stderr.strip().splitlines()[-1] and "Traceback" not in res.stderr  # (argparse: usage above)


@pytest.mark.parametrize("planner", list(PLANNERS))
def test_plan_json_for_every_planner_is_valid_and_exact(planner, tmp_path):
    res = adrrt("plan", str(ROOT / "scenarios" / "paper" / "S5.json"), "--planner", planner, "--json",
                "--time-budget", "0.3", "--smooth")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    problem = load_problem(ROOT / "scenarios" / "paper" / "S5.json")
    assert data["status"] == "solved" and exact_check(problem, data["path"])
    assert exact_check(problem, data["smoothed_path"])
    assert data["stopped_by"] == "time"


def test_one_crash_seen_by_both_checks_counts_once_and_sets_the_outcome():
    rec = RunRecorder(RunSummary("s", "ad-rrt-star", 1), "ego", 0.1)
    rec.summary.outcome, rec.summary.arrived = "arrived", True

    class C:  # a libsumo collision record
        collider, victim, type, lane = "ego", "car7", "collision", "E_0"

    rec.sumo_step(10.0, [C()], 1)
    rec.own_overlaps(10.0, ["car7"])
    rec.own_overlaps(10.1, ["car7"])
    rec.own_overlaps(30.0, [])
    rec.own_overlaps(30.1, ["car9"])
    s = rec.finish(40.0)
    assert (s.collisions, s.collisions_sumo, s.collisions_own) == (2, 1, 2)
    assert s.outcome == "collision" and s.arrived
    assert "2 collision(s)" in s.reason and "car7" in s.reason and "then arrived" in s.reason


# scenarios built in Python are validated like files -------------------------------------------------------------
@pytest.mark.parametrize("make,match", [
    (lambda: EgoSpec("A", "B", max_accel_mps2=-1.0), "max_accel_mps2"),
    (lambda: EgoSpec("A", "B", length_m=0.0), "length_m"),
    (lambda: EgoSpec("A", "B", comfort_decel_mps2=0.0), "comfort_decel_mps2"),
    (lambda: PlannerSpec(replan_hz=0.5), "replan_hz"),
    (lambda: PlannerSpec(max_samples=-1), "max_samples"),
    (lambda: PlannerSpec(time_budget_s=0.0), "time_budget_s"),
    (lambda: PlannerSpec(name=3), "3"),
    (lambda: PlannerSpec(variant="fast"), "variant 'fast'"),
    (lambda: PlannerSpec(ad_rrt_star=(("guide_bias", 2),)), "guide_bias must be a share"),
    (lambda: PlannerSpec(ad_rrt_star=(("nope", 1),)), r"unknown AD-RRT\* parameter\(s\) nope"),
    (lambda: Scenario("s", "grid", EgoSpec("A", "B"), duration_s=math.nan), "duration_s"),
    (lambda: Scenario("s", "grid", EgoSpec("A", "B"), step_length_s=1e-9), "step_length_s"),
    (lambda: Scenario("s", "grid", EgoSpec("A", "B", depart_s=500.0), duration_s=100.0), "depart_s"),
    (lambda: Scenario("s", "grid", EgoSpec("A", "B"), seed=2 ** 40), "seed"),
])
def test_scenario_objects_are_validated(make, match):
    with pytest.raises(ScenarioError, match=match):
        make()


def test_scenario_planner_variant_and_parameters_from_the_file(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('net = "grid"\n[ego]\nfrom = "A0A1"\nto = "B1B2"\n[planner]\nvariant = "paper"\n'
                    '[planner.ad_rrt_star]\nguide_bias = 0.1\n')
    spec = load_scenario(path).planner
    assert spec.driver == "ad-rrt-star:paper" and spec.ad_rrt_star == (("guide_bias", 0.1),)
    assert load_scenario(path, {"planner.name": "rrt-star"}).planner.driver == "rrt-star"
    with pytest.raises(ScenarioError, match=r"s.toml: planner.*guide_bias must be a share"):
        load_scenario(path, {"planner.ad_rrt_star.guide_bias": 3})
    with pytest.raises(ScenarioError, match="planner.ad_rrt_star must be a table"):
        load_scenario(path, {"planner.ad_rrt_star": 3})


# sweep integrity ------------------------------------------------------------------------------------------------
def _sweep(tmp_path, body: str) -> Path:
    (tmp_path / "a.toml").write_text((ROOT / "scenarios" / "arterial_left_turn.toml").read_text())
    path = tmp_path / "sweep.toml"
    path.write_text(textwrap.dedent(body))
    return path


@pytest.mark.parametrize("body,match", [
    ('scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\nseeds = [1, 1]\n', "seeds lists 1 twice"),
    ('scenarios = ["a.toml", "a.toml"]\ndensities_veh_per_h_per_km = [0]\n', "scenarios lists"),
    ('scenarios = ["a.toml", "b.toml"]\ndensities_veh_per_h_per_km = [0]\n', "the same file content"),
    ('scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0, 0.0]\n', "densities_veh_per_h_per_km lists"),
    ('scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\nplanners = ["sumo", "sumo"]\n', "planners lists"),
    ('scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\ntimeout_s = nan\n', "timeout_s"),
    ('scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\nseeds = [4294967296]\n', "at most"),
])
def test_sweeps_that_would_lose_or_merge_runs_are_refused(tmp_path, body, match):
    (tmp_path / "b.toml").write_text((ROOT / "scenarios" / "arterial_left_turn.toml").read_text())
    with pytest.raises(SweepError, match=match):
        load_sweep(_sweep(tmp_path, body))


def test_run_ids_follow_the_scenario_files_content(tmp_path):
    path = _sweep(tmp_path, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n')
    before = [r.run_id for r in load_sweep(path).runs()]
    assert before == [r.run_id for r in load_sweep(path).runs()]
    scenario = tmp_path / "a.toml"
    scenario.write_text(scenario.read_text().replace("duration_s = ", "duration_s = 1"))
    after = [r.run_id for r in load_sweep(path).runs()]
    assert not set(before) & set(after)
    # a name that would climb out of the results folder becomes a plain file name
    scenario.write_text(scenario.read_text().replace('name = "arterial-left-turn"', 'name = "../../x"'))
    assert load_scenario(scenario).name == "../../x"
    assert all("/" not in r.run_id and not r.run_id.startswith(".") for r in load_sweep(path).runs())


# a table of bad inputs ----------------------------------------------------------------------------------------
def _problem(tmp_path, text: str) -> str:
    p = tmp_path / "p.json"
    p.write_text(text)
    return str(p)


GOOD = '{"bounds": [0, 0, 20, 10], "start": [1, 5], "goal": [19, 5], "obstacles": []}'


def _file(t, name: str, text: str = "x") -> str:
    """A file in the test's folder (where a folder is expected)."""
    (t / name).write_text(text)
    return str(t / name)


@pytest.mark.parametrize("argv,culprit", [
    (lambda t: ["plan", _problem(t, GOOD), "--seed", "-1"], "seed"),
    (lambda t: ["plan", _problem(t, GOOD.replace('"obstacles"', '"robot_radius_m": "big", "obstacles"'))],
     "robot_radius_m"),
    (lambda t: ["plan", _problem(t, GOOD.replace('"obstacles"', '"goal_tolerance_m": [1], "obstacles"'))],
     "goal_tolerance_m"),
    (lambda t: ["plan", _problem(t, "[" * 100000 + "]" * 100000)], "nested"),
    (lambda t: ["plan", _problem(t, GOOD.replace("20", "1" * 5000))], "p.json"),
    (lambda t: ["plan", _problem(t, GOOD), "--plot", str(t / "missing" / "x.png")], "does not exist"),
    (lambda t: ["plan", _problem(t, GOOD), "--plot", str(t / "x.xyz")], ".xyz"),
    (lambda t: ["route", "--net", "arterial", "--from", "W_J1", "--to", "J2_E", "--lane-change-penalty", "nan"],
     "--lane-change-penalty"),
    (lambda t: ["route", "--net", "arterial", "--from", "W_J1", "--to", "J2_E", "--lane-change-penalty", "inf"],
     "--lane-change-penalty"),
    (lambda t: ["route", "--net", "arterial", "--from", "-nope#1", "--to", "J2_E"], "-nope#1"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--dask-local", "-1", "--out", str(t / "o")], "--dask-local"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--dask-local", "0", "--out", str(t / "o")], "--dask-local"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--scheduler", "not a url", "--out", str(t / "o")], "not a url"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--scheduler", "file:///x", "--out", str(t / "o")], "file:///x"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--scheduler", "tcp://127.0.0.1:1", "--out", str(t / "o")], "tcp://127.0.0.1:1"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--artifacts", _file(t, "afile"), "--out", str(t / "o")], "afile"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--artifacts", str(t / "afile2" / "x"), "--out", str(t / "o")] if _file(t, "afile2") else [],
     "afile2"),
    (lambda t: ["sweep", _sweep(t, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0]\n').as_posix(),
                "--jobqueue", "slurm", "--jobqueue-config", _file(t, "bad.toml", "= nope"), "--out", str(t / "o")],
     "bad.toml"),
    (lambda t: ["merge", str(t / "nowhere"), "--out", str(t / "o")], "nowhere"),
    (lambda t: ["merge", _file(t, "sweep.json", "{not json").rsplit("/", 1)[0], "--out", str(t / "o")],
     "not a sweep's manifest"),
])
def test_bad_plan_route_and_sweep_input(tmp_path, argv, culprit):
    args = argv(tmp_path)
    one_line_exit_2(adrrt(*args, timeout=300), culprit)
    assert not (tmp_path / "o").exists()


SCEN = (ROOT / "scenarios" / "arterial_left_turn.toml").read_text()


@pytest.mark.parametrize("text,extra,culprit", [
    (SCEN + "\n[planner]\nmax_samples = -5\n", [], "max_samples"),
    (SCEN + "\n[planner]\ntime_budget_s = 0\n", [], "time_budget_s"),
    (SCEN.replace("duration_s = ", "duration_s = nan #"), [], "duration_s"),
    (SCEN.replace("duration_s = ", "duration_s = inf #"), [], "duration_s"),
    ('step_length_s = 1e-9\n' + SCEN, [], "step_length_s"),
    ('step_length_s = 1000.0\n' + SCEN, [], "step_length_s"),
    (SCEN.replace("[ego]", "[ego]\nlength_m = 0.0"), [], "length_m"),
    (SCEN.replace("[ego]", "[ego]\nmax_speed_mps = 0.0"), [], "max_speed_mps"),
    (SCEN.replace("[ego]", "[ego]\ncomfort_decel_mps2 = 0.0"), [], "comfort_decel_mps2"),
    (SCEN, ["--set", "ego.depart_s=1000.0"], "depart_s"),
    (SCEN, ["--seed", str(2 ** 33)], "--seed"),
    (SCEN + '\n[[vehicles]]\nid = "x"\nroute = ["W_J1"]\ndepart_lane = 99\n', [], "depart_lane 99"),
    (SCEN + '\n[[vehicles]]\nid = "x"\nroute = ["W_J1"]\ndepart_lane = -3\n', [], "depart_lane"),
    (SCEN + '\n[[vehicles]]\nid = "x"\nroute = ["W_J1"]\n[[vehicles]]\nid = "x"\nroute = ["W_J1"]\n', [], "'x'"),
    (SCEN + '\n[[vehicles]]\nid = "ego"\nroute = ["W_J1"]\n', [], "'ego'"),
    (SCEN + '\n[[vehicles]]\nid = "x"\nroute = ["W_J1", "J2_E"]\n', [], "does not connect"),
    (SCEN + '\nplanner = 3\n', [], "planner"),
    (SCEN, ["--set", "planner=3"], "planner"),
    (SCEN, ["--set", "vehicles=[1]"], "vehicles[0]"),
    (SCEN, ["--fcd-radius", "nan"], "--fcd-radius"),
])
def test_bad_run_input_writes_nothing(tmp_path, text, extra, culprit):
    path = tmp_path / "s.toml"
    path.write_text(text)
    out = tmp_path / "out"
    one_line_exit_2(adrrt("run", str(path), "--out", str(out), *extra), culprit)
    assert not out.exists()


def test_non_utf8_scenario_and_out_folders_that_cannot_be_used(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(SCEN.replace("left turn", "l\xe9ft turn").encode("latin-1") + b"\n# caf\xe9\n")
    one_line_exit_2(adrrt("run", str(path), "--out", str(tmp_path / "o")), "UTF-8")
    good = tmp_path / "good.toml"
    good.write_text(SCEN)
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    for out in (a_file, a_file / "below"):
        one_line_exit_2(adrrt("run", str(good), "--out", str(out)), "is a file")
        one_line_exit_2(adrrt("report", str(tmp_path), "--out", str(out)), "")
    assert a_file.read_text() == "x"


def test_an_earlier_run_is_kept_unless_forced(tmp_path):
    scen = tmp_path / "short.toml"
    scen.write_text(SCEN)
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text('{"old": true}')
    (out / "notes.txt").write_text("mine")
    one_line_exit_2(adrrt("run", str(scen), "--out", str(out), "--set", "duration_s=8.0"), "--force")
    assert (out / "summary.json").read_text() == '{"old": true}'
    res = adrrt("run", str(scen), "--out", str(out), "--set", "duration_s=8.0", "--force")
    assert res.returncode in (0, 1), res.stderr
    assert json.loads((out / "summary.json").read_text())["scenario"] == "arterial-left-turn"
    assert (out / "notes.txt").read_text() == "mine"


def test_a_scenario_name_cannot_write_outside_the_results_folder(tmp_path):
    scen = tmp_path / "climb.toml"
    scen.write_text(SCEN.replace('name = "arterial-left-turn"', 'name = "../../climbed"'))
    import os
    import subprocess
    import sys

    res = subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", "run", str(scen), "--set", "duration_s=5.0"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=600,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert res.returncode in (0, 1), res.stderr
    made = [p for p in (tmp_path / "results").iterdir()]
    assert [p.name for p in made] == ["climbed-ad-rrt-star-seed1"]
    assert not (tmp_path.parent / "climbed-ad-rrt-star-seed1").exists()


def test_report_names_a_damaged_results_row(tmp_path):
    results = tmp_path / "sweep" / "results"
    results.mkdir(parents=True)
    (results / "r1.parquet").write_bytes(b"PAR1 not really")
    one_line_exit_2(adrrt("report", str(tmp_path / "sweep"), "--out", str(tmp_path / "rep")), "r1.parquet")


def test_plan_api_rejects_a_negative_seed():
    problem = problem_from_dict(json.loads(GOOD))
    with pytest.raises(InvalidRequest, match="seed"):
        plan(problem, "rrt-star", seed=-1)


def test_output_into_a_closed_pipe_is_no_traceback(tmp_path):
    import subprocess
    import sys

    sweep = _sweep(tmp_path, 'scenarios = ["a.toml"]\ndensities_veh_per_h_per_km = [0, 5, 10]\nseeds = 400\n')
    proc = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "sweep", str(sweep), "--dry-run"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, bufsize=0)
    proc.stdout.read(10)
    proc.stdout.close()  # like `| head -c 10`
    _, err = proc.communicate(timeout=120)
    assert b"Traceback" not in err and proc.returncode in (0, 141)
