"""Bad problems and requests: typed errors in the API, one line and exit code 2 in the CLI."""

from __future__ import annotations

import json

import pytest

from adrrt_sumo.errors import InvalidProblem, InvalidRequest, ProblemFileError
from adrrt_sumo.obstacles.synthetic import corridor_world
from adrrt_sumo.planner.api import plan
from adrrt_sumo.planning_problem import load_problem, problem_from_dict, problem_to_dict, save_problem
from adrrt_sumo.planner.result import Termination
from helpers import adrrt

BASE = {"bounds": [0, 0, 20, 10], "start": [1, 5], "goal": [19, 5], "obstacles": [[[8, 2], [12, 2], [12, 8], [8, 8]]]}


def variant(**changes):
    d = json.loads(json.dumps(BASE))
    d.update(changes)
    return d


@pytest.mark.parametrize("data,match", [
    (variant(start=[10, 5]), "start .* inside an obstacle"),
    (variant(goal=[25, 5]), "goal .* outside the bounds"),
    (variant(start=[float("nan"), 5]), "start has a non-finite"),
    (variant(goal=[float("inf"), 5]), "goal has a non-finite"),
    (variant(obstacles=[[[0, 0], [4, 4], [4, 0], [0, 4]]]), "obstacle 0 is not a simple polygon"),
    (variant(obstacles=[[]]), "obstacle 0 needs at least 3"),
    (variant(obstacles=[[[0, 0], [1, 1], [2, 2]]]), "obstacle 0 is degenerate"),
    (variant(bounds=[0, 0, -1, 10]), "bounds .* are empty"),
    (variant(robot_radius_m=-1), "robot_radius_m"),
    (variant(start=[1, 5], robot_radius_m=7.5), "start .* inside an obstacle"),
])
def test_invalid_problems(data, match):
    with pytest.raises(InvalidProblem, match=match):
        problem_from_dict(data, "p.json")


def test_file_errors(tmp_path):
    with pytest.raises(ProblemFileError, match="not found"):
        load_problem(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(ProblemFileError, match="bad.json is not valid JSON"):
        load_problem(bad)
    keys = tmp_path / "keys.json"
    keys.write_text(json.dumps({"bounds": [0, 0, 1, 1], "start": [0.5, 0.5]}))
    with pytest.raises(ProblemFileError, match="missing key.*goal"):
        load_problem(keys)
    extra = tmp_path / "extra.json"
    extra.write_text(json.dumps(variant(obstacle=[])))
    with pytest.raises(ProblemFileError, match="unknown key.*obstacle"):
        load_problem(extra)


def test_round_trip(tmp_path):
    problem = corridor_world(50, 1)
    path = tmp_path / "w.json"
    save_problem(problem, path)
    again = load_problem(path)
    assert problem_to_dict(again) == problem_to_dict(problem)


def test_bad_requests():
    problem = problem_from_dict(BASE)
    with pytest.raises(InvalidRequest, match="unknown planner 'rrt'"):
        plan(problem, "rrt")
    with pytest.raises(InvalidRequest, match="time budget"):
        plan(problem, time_budget_s=-1.0)
    with pytest.raises(InvalidRequest, match="max_nodes"):
        Termination(max_nodes=0)




def test_cli_plan_json_and_plot(tmp_path):
    path = tmp_path / "w.json"
    save_problem(corridor_world(50, 2), path)
    png = tmp_path / "plan.png"
    out = adrrt("plan", str(path), "--planner", "rrt-star", "--time-budget", "0.3", "--seed", "3", "--json",
                "--plot", str(png))
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert {"status", "path", "cost_m", "nodes", "time_to_first_s", "elapsed_s", "cost_trace"} <= set(data)
    assert data["status"] == "solved" and data["seed"] == 3 and len(data["path"]) >= 2
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_cli_bad_input_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2")
    inside = tmp_path / "inside.json"
    inside.write_text(json.dumps(variant(start=[10, 5])))
    good = tmp_path / "good.json"
    good.write_text(json.dumps(BASE))
    cases = [
        (["plan", str(tmp_path / "none.json")], "none.json"),
        (["plan", str(bad)], "bad.json"),
        (["plan", str(inside)], "start [10.0, 5.0] is inside an obstacle"),
        (["plan", str(good), "--planner", "bogus"], "'bogus'"),
        (["plan", str(good), "--time-budget", "-2"], "-2"),
    ]
    for args, culprit in cases:
        out = adrrt(*args)
        assert out.returncode == 2, (args, out.stderr)
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and culprit in lines[0] and "Traceback" not in out.stderr, out.stderr
