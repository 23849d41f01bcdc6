"""The README's two start-up commands stay true: CI runs the second one verbatim."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def start_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    section = text.split("## Start here", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```sh\n(.+?)\n```", section)


def test_exactly_two_start_commands_and_ci_runs_the_test_one():
    commands = start_commands()
    assert len(commands) == 2
    install_and_run, install_and_test = commands
    assert install_and_run.startswith("pip install") and "adrrt " in install_and_run
    assert "pytest" in install_and_test
    ci = (ROOT / ".ci" / "run").read_text().splitlines()
    assert install_and_test in ci


def test_demo_runs_the_main_job_on_the_default_network(tmp_path):
    """`adrrt demo` (the first start command's job): the default scenario, on the network sumo_nets/index.toml
    names as default, arrives without collision, and its SUMO-driver baseline runs beside it."""
    import json
    import subprocess
    import sys
    import tomllib

    from adrrt_sumo.cli import DEMO_SCENARIO
    from adrrt_sumo.network.catalog import default_network

    scenario = tomllib.loads((ROOT / "scenarios" / f"{DEMO_SCENARIO}.toml").read_text())
    assert scenario["net"] == default_network()
    out = tmp_path / "demo"
    done = subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", "demo", "--out", str(out)], capture_output=True,
                          text=True, timeout=900, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    ours = json.loads((out / "summary.json").read_text())
    base = json.loads((out / "baseline-sumo" / "summary.json").read_text())
    assert ours["outcome"] == "arrived" and ours["collisions_sumo"] == ours["collisions_own"] == 0
    assert ours["turns_made"] == ours["turns_on_route"] == 3 and ours["lane_changes"] >= 1
    assert base["driver"] == "sumo" and base["outcome"] == "arrived"
    # every replan that kept the previous path is counted under exactly one reason
    reasons = ("replans_no_free_region", "replans_blocked_ends", "replans_no_solution", "replans_too_sharp",
               "replans_too_late")
    assert ours["replans_failed"] == sum(ours[k] for k in reasons) and ours["replans_failed"] < ours["replans"]
    # both drivers write the same outputs, with the same columns (centres, math headings, empty cells)
    import pandas as pd

    ours_traj = pd.read_csv(out / "trajectory.csv")
    base_traj = pd.read_csv(out / "baseline-sumo" / "trajectory.csv")
    assert list(ours_traj.columns) == list(base_traj.columns)
    assert not (base_traj[["gap_m", "ttc_s"]].abs() == float("inf")).any().any()
    # the route coordinate is measured the same way for both: both trips end at the end of the route
    assert abs(base_traj.route_s_m.iloc[-1] - ours_traj.route_s_m.iloc[-1]) < 10.0
    for folder in (out, out / "baseline-sumo"):
        for name in ("summary.json", "trajectory.csv", "fcd.xml", "path.png"):
            assert (folder / name).stat().st_size > 0, folder / name


def test_readme_python_examples_run(monkeypatch):
    """Every ```python block of the README runs as written (from the checkout's root); the Python API's
    block writes a run folder, so tests/test_first_hour.py runs it from a user's folder instead."""
    text = (ROOT / "README.md").read_text()
    blocks = [b for b in re.findall(r"```python\n(.+?)\n```", text, flags=re.S) if "api.run(" not in b]
    assert blocks
    monkeypatch.chdir(ROOT)
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {})


def test_the_command_table_names_only_what_the_parser_accepts():
    """Each row of the README's command table is a subcommand the CLI has, with options it accepts (and
    `adrrt report` takes RESULTS_DIR alone: --out has a default); every subcommand has a row."""
    from adrrt_sumo.cli import build_parser

    table = (ROOT / "README.md").read_text().split("## Commands", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| `adrrt (\w+)([^`]*)`", table, flags=re.M)
    assert rows
    sub = next(a for a in build_parser()._actions if a.__class__.__name__ == "_SubParsersAction")
    for name, rest in rows:
        assert name in sub.choices, name
        known = {s for a in sub.choices[name]._actions for s in a.option_strings}
        for flag in re.findall(r"--[a-z][a-z-]*", rest):
            assert flag in known, (name, flag)
    assert set(sub.choices) == {name for name, _ in rows}
    report = sub.choices["report"].parse_args(["some/folder"])
    assert report.out is None and report.results == "some/folder"
