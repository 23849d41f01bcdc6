"""A SUMO user's first hour (issue 25): their own scenario as they type it, from a folder outside the
checkout, with relative paths: the SUMO wheel's game scenarios (A10KW by --ego-id, fokr_bs_demo's
gzipped demand, cross's flows and held lights), each run replayed from another folder, a shipped
scenario by name, the README's Python example, and Ctrl-C during a run.

Runs are short (a few tens of simulated seconds, egos that depart early); nothing depends on timing."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from adrrt_sumo.decision.stall import StallClock
from adrrt_sumo.sumo_config import read_demand, read_sumocfg, write_fixed_time_lights
from adrrt_sumo.sumo_home import sumo_home

ROOT = Path(__file__).resolve().parents[1]
GAME = Path(sumo_home()) / "tools" / "game"


def adrrt(cwd: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """``adrrt ARGS`` typed in ``cwd`` (the package is installed; the checkout is not the folder)."""
    return subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", *args], capture_output=True, text=True,
                          timeout=timeout, cwd=cwd)


@pytest.fixture(scope="module")
def user(tmp_path_factory) -> Path:
    """The user's working folder, outside the checkout; a relative path to the wheel's game folder."""
    home = tmp_path_factory.mktemp("user")
    (home / "game").symlink_to(GAME)
    return home


@pytest.fixture(scope="module")
def elsewhere(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("elsewhere")


# the three configurations, each with a vehicle that departs early and a short run
RUNS = {
    "A10KW": ("game/A10KW.sumocfg", "veh2", "duration_s=40", "results/A10KW-veh2-ad-rrt-star-seed1"),
    "fokr_bs_demo": ("game/fokr_bs_demo.sumocfg", "1695567604691660", "duration_s=54030",
                     "results/fokr_bs_demo-1695567604691660-ad-rrt-star-seed1"),
    "cross": ("game/cross.sumocfg", "1_left.0", "duration_s=60", "results/cross-1_left.0-ad-rrt-star-seed1"),
}


@pytest.mark.parametrize("name", list(RUNS))
def test_own_sumocfg_with_relative_paths_and_its_replay(user, elsewhere, name):
    """``adrrt run --sumocfg game/X.sumocfg --ego-id V`` with the default (relative) ``--out``, then
    ``adrrt replay results/... --headless`` from another folder: both work, run.sumocfg's paths are its
    own folder's or absolute, nothing on stdout says "Retrying"."""
    cfg, vid, duration, out = RUNS[name]
    res = adrrt(user, "run", "--sumocfg", cfg, "--ego-id", vid, "--set", duration)
    assert res.returncode in (0, 1), res.stdout + res.stderr
    summary = json.loads((user / out / "summary.json").read_text())
    assert summary["outcome"] != "error", summary["reason"]
    assert summary["travel_time_s"] is not None or summary["outcome"] in ("timeout", "blocked")
    assert "Retrying" not in res.stdout
    # SUMO's own messages (A10KW's configuration is verbose) go to a log in the run folder, said in one
    # line; our stdout is ours
    assert "Loading" not in res.stdout and "sumo.log" in res.stderr, res.stdout
    if name == "A10KW":
        assert "Loading net-file" in (user / out / "sumo.log").read_text()
    # simulated time counts from the configuration's begin (fokr_bs_demo's is 54,000 s)
    begin = {"fokr_bs_demo": 54000.0}.get(name, 0.0)
    assert summary["begin_s"] == begin and 0 < summary["sim_time_s"] <= 61, summary["sim_time_s"]
    last = res.stdout.strip().splitlines()[-1]
    assert last.startswith(f"{summary['sim_time_s']:.1f} s simulated"), last
    assert (f"SUMO's clock {begin:g}-" in last) == bool(begin), last
    if name in ("A10KW", "cross"):  # the game's held lights are replaced, said in one line
        assert "fixed-time copies" in res.stderr and (user / out / "fixed_lights.add.xml").is_file()
    folder = user / out
    for item in re.findall(r'value="([^"]+)"', (folder / "run.sumocfg").read_text()):
        for path in item.split(","):
            if path.endswith(".xml") or path.endswith(".gz"):
                p = Path(path)
                assert (p if p.is_absolute() else folder / p).is_file(), (path, "in run.sumocfg")
    before = {p: (p.stat().st_mtime_ns, p.stat().st_size) for p in folder.iterdir() if p.is_file()}
    rep = adrrt(elsewhere, "replay", str(folder.relative_to(elsewhere, walk_up=True))
                if sys.version_info >= (3, 12) else os.path.relpath(folder, elsewhere), "--headless")
    assert rep.returncode == 0, rep.stdout + rep.stderr
    assert "Retrying" not in rep.stdout
    assert (folder / "replay" / "fcd.xml").stat().st_size > 0
    # the run's own outputs are the run's: a replay writes into replay/ only (A10KW's additional file
    # dumps tlsstate.xml and netstate.xml, which a replay used to rewrite in the run folder)
    after = {p: (p.stat().st_mtime_ns, p.stat().st_size) for p in folder.iterdir() if p.is_file()}
    assert after == before
    # the run's folder reported on one screen, from another folder, without --out
    rep = adrrt(elsewhere, "report", str(folder))
    assert rep.returncode == 0, rep.stdout + rep.stderr
    assert rep.stdout.splitlines()[0].startswith(f"{summary['scenario']} [ad-rrt-star, seed 1]: {summary['outcome']}")
    assert "s simulated" in rep.stdout and "path.png" in rep.stdout and len(rep.stdout.splitlines()) < 25


def test_shipped_scenario_by_name_from_any_folder(user):
    listed = adrrt(user, "scenarios")
    assert listed.returncode == 0 and "arterial_overtake" in listed.stdout
    res = adrrt(user, "run", "arterial_overtake", "--set", "duration_s=15", "--out", "overtake")
    assert res.returncode in (0, 1), res.stdout + res.stderr
    assert json.loads((user / "overtake" / "summary.json").read_text())["scenario"] == "arterial-overtake"
    bad = adrrt(user, "run", "arterial_overtak")
    assert bad.returncode == 2 and "arterial_overtake" in bad.stderr and len(bad.stderr.splitlines()) == 1
    edges = adrrt(user, "edges", "--net", "arterial", "--near", "150,250", "--radius", "10")
    assert edges.returncode == 0 and "W_J1" in edges.stdout, edges.stdout + edges.stderr


def test_readme_python_api_example(user):
    """The README's Python API block, run as written in the user's folder."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## Python API", 1)[1].split("\n## ", 1)[0]
    code = re.findall(r"```python\n(.+?)\n```", section, flags=re.S)[0]
    cwd = os.getcwd()
    os.chdir(user)
    try:
        scope: dict = {}
        exec(compile(code, "README.md", "exec"), scope)
    finally:
        os.chdir(cwd)
    result = scope["result"]
    assert result.summary.scenario == "arterial-overtake" and len(result.trajectory) > 10
    assert {"time_s", "x_m", "y_m", "speed_mps"} <= set(result.trajectory.columns)


def test_ctrl_c_leaves_an_interrupted_summary(user):
    """SIGINT once the run's SUMO has started (its run.sumocfg exists): exit code 130, summary.json
    with outcome ``interrupted`` saying how far it got, and trajectory.csv."""
    out = user / "interrupted"
    # a test runner's worker may ignore SIGINT, and a child inherits that: the run gets Ctrl-C as a user's would
    proc = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.cli", "run", "arterial_overtake", "--out",
                             str(out)], cwd=user, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 300
        while not (out / "run.sumocfg").is_file() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, stdout + stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "interrupted" and "Ctrl-C" in summary["reason"], summary["reason"]
    assert (out / "trajectory.csv").is_file()
    assert "interrupted" in stdout


def test_small_things(user, tmp_path):
    """Bad input is one line and exit code 2, nothing written: someone's folder as --out, a misspelled
    key (the known keys listed), a flow's vehicle that does not exist; report on a run folder."""
    theirs = user / "theirs"
    theirs.mkdir()
    (theirs / "notes.txt").write_text("mine\n")
    res = adrrt(user, "run", "arterial_overtake", "--out", "theirs")
    assert res.returncode == 2 and "notes.txt" in res.stderr and len(res.stderr.splitlines()) == 1
    assert sorted(p.name for p in theirs.iterdir()) == ["notes.txt"]
    scenario = user / "typo.toml"
    scenario.write_text('net = "arterial"\nduraton_s = 10\n[ego]\nfrom = "W_J1"\nto = "J2_E"\n')
    res = adrrt(user, "run", "typo.toml", "--out", "typo")
    assert res.returncode == 2 and "duraton_s" in res.stderr and "duration_s" in res.stderr
    assert not (user / "typo").exists()
    res = adrrt(user, "run", "--sumocfg", "game/cross.sumocfg", "--ego-id", "1_left.x", "--out", "nope")
    assert res.returncode == 2 and "1_left.N" in res.stderr and not (user / "nope").exists(), res.stderr
    (user / "runs" / "one").mkdir(parents=True)
    (user / "runs" / "one" / "summary.json").write_text("{}")
    res = adrrt(user, "report", "runs", "--out", "report")
    assert res.returncode == 2 and "not a sweep" in res.stderr and len(res.stderr.splitlines()) == 1, res.stderr
    # a late-begin configuration's duration_s is its end on SUMO's clock: a length is refused with the hint
    res = adrrt(user, "run", "--sumocfg", "game/fokr_bs_demo.sumocfg", "--ego-id", "1695567604691660",
                "--set", "duration_s=40", "--out", "late")
    assert res.returncode == 2 and "duration_s=54060" in res.stderr and not (user / "late").exists(), res.stderr
    # a flow's vehicle that departs at the configuration's end (fkk_in's end is 180 s): said in those words
    res = adrrt(user, "run", "--sumocfg", "game/fkk_in.sumocfg", "--ego-id", "4_left0.16", "--out", "end")
    assert res.returncode == 2 and "departs at 180 s" in res.stderr and "--set duration_s=" in res.stderr, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and not (user / "end").exists(), res.stderr


def test_gzipped_inputs_and_flows_read_as_sumo_reads_them(tmp_path):
    cfg = read_sumocfg(GAME / "fokr_bs_demo.sumocfg")
    demand = read_demand(cfg.route_files)
    assert demand.vehicles["1695567604691660"].edges == ("-3", "5")
    assert write_fixed_time_lights(GAME / "fkk_in" / "ingolstadt.net.xml.gz", tmp_path / "l.add.xml") > 0
    cross = read_demand(read_sumocfg(GAME / "cross.sumocfg").route_files)
    v = cross.vehicle("1_left.2")
    assert v is not None and v.depart_s == 90.0 and v.edges
    assert cross.vehicle("1_left.x") is None and "1_left.N" in cross.why_not("1_left.x")


def test_a_red_light_stops_the_stall_clock():
    clock = StallClock(progress_m=0.5)
    clock.start(0.0, 100.0)
    for k in range(1, 901):  # 90 s at a red, not moving
        clock.update(k * 0.1, 100.0, waiting_for_red=True)
    assert clock.stalled_s(90.0) < 1e-6
    for k in range(901, 1502):  # then 60 s stuck at a green
        clock.update(k * 0.1, 100.0, waiting_for_red=False)
    assert abs(clock.stalled_s(150.1) - 60.1) < 1e-6
    clock.update(150.2, 101.0, waiting_for_red=False)
    assert clock.stalled_s(150.2) == 0.0


PROGRAM_PROBE = """
import json, sys, libsumo
libsumo.start(["sumo", "-c", sys.argv[1], "--end", "1", "--no-step-log", "true"])
out = {}
for tls in libsumo.trafficlight.getIDList():
    running = libsumo.trafficlight.getProgram(tls)
    logic = [lg for lg in libsumo.trafficlight.getAllProgramLogics(tls) if lg.programID == running][0]
    out[tls] = [p.duration for p in logic.phases]
libsumo.close()
print(json.dumps(out))
"""


def test_lights_fixed_runs_fixed_time_copies_in_sumo(user):
    """``--lights fixed`` on the arterial (its lights cycle 42 s greens, which ``auto`` keeps): every light
    runs a copy of its program with each phase at most 30 s, as SUMO itself reports from the run's own
    configuration, and the run says so in one line."""
    res = adrrt(user, "run", "arterial_overtake", "--planner", "sumo", "--lights", "fixed", "--set", "duration_s=3",
                "--out", "fixed")
    assert res.returncode in (0, 1), res.stdout + res.stderr
    said = [ln for ln in res.stderr.splitlines() if "fixed-time copies" in ln]
    assert len(said) == 1 and "(--lights fixed)" in said[0], res.stderr
    net = re.findall(r'<phase duration="([0-9.]+)"', (ROOT / "sumo_nets" / "arterial.net.xml").read_text())
    assert max(map(float, net)) > 30
    probe = subprocess.run([sys.executable, "-c", PROGRAM_PROBE, str(user / "fixed" / "run.sumocfg")],
                           capture_output=True, text=True, timeout=120, cwd=user)
    programs = json.loads(probe.stdout.strip().splitlines()[-1])
    assert sorted(programs) == ["J1", "J2"], programs
    for tls, phases in programs.items():
        assert max(phases) <= 30 and len(phases) == 4, (tls, phases)
    # the default (auto) leaves lights that cycle as they are
    from adrrt_sumo.sim.lights import fixed_lights

    assert fixed_lights("auto", ROOT / "sumo_nets" / "arterial.net.xml", (), user, "arterial") is None


def test_an_ego_not_inserted_says_why(user):
    """A car standing on the ego's departure position all run long: SUMO tries to insert the ego every
    step, and the run ends saying its departure lane was full, with who stands there; a departure past
    the run's end is refused before anything runs."""
    scenario = user / "blocked.toml"
    scenario.write_text('name = "blocked-departure"\nnet = "arterial"\nduration_s = 4.0\n'
                        '[ego]\nfrom = "W_J1_0"\nto = "J2_E"\ndepart_s = 1.0\ndepart_speed_mps = 8.0\n'
                        '[[vehicles]]\nid = "standing"\nroute = ["W_J1", "J1_J2", "J2_E"]\ndepart_s = 0.0\n'
                        'depart_lane = 0\ndepart_pos_m = 5.0\nstop_lane = 0\nstop_pos_m = 10.0\n'
                        'stop_duration_s = 1000.0\n')
    res = adrrt(user, "run", "blocked.toml", "--planner", "sumo", "--out", "blocked")
    assert res.returncode == 1, res.stdout + res.stderr
    summary = json.loads((user / "blocked" / "summary.json").read_text())
    assert summary["outcome"] == "error" and summary["reason"].startswith(
        "the ego was never inserted: its departure lane was full on W_J1 (1 vehicles there at the end, 1 of them "
        "standing); SUMO tried every step from 1 s to 4"), summary["reason"]
    late = adrrt(user, "run", "blocked.toml", "--planner", "sumo", "--set", "ego.depart_s=5", "--out", "late")
    assert late.returncode == 2 and "ego.depart_s 5 is not before duration_s 4" in late.stderr, late.stderr
    assert len(late.stderr.splitlines()) == 1 and not (user / "late").exists()


FLEET_CTRL_C = """
import os, signal, sys
from adrrt_sumo.cli import main
from adrrt_sumo.sim.session import SumoSession

steps, real_step = int(sys.argv[1]), SumoSession.step

def step(self):  # Ctrl-C (a real SIGINT to this process) once SUMO has made that many steps
    t = real_step(self)
    step.n = getattr(step, "n", 0) + 1
    if step.n == steps:
        os.kill(os.getpid(), signal.SIGINT)
    return t

SumoSession.step = step
sys.exit(main(sys.argv[2:]))
"""


def test_ctrl_c_during_a_fleet_run_says_how_far_it_got(user):
    """A fleet (two vehicles of the grid's traffic, SUMO's driver) interrupted after 100 steps: exit code
    130, an ``interrupted`` summary whose reason and ``sim_time_s`` give the simulated time reached."""
    scenario = user / "fleet.toml"
    scenario.write_text((ROOT / "scenarios" / "grid_penetration.toml").read_text()
                        .replace("share = 0.2", "count = 2").replace("end_s = 150.0", "end_s = 40.0"))
    done = subprocess.run([sys.executable, "-c", FLEET_CTRL_C, "100", "run", str(scenario), "--planner", "sumo",
                           "--out", "fleet"], capture_output=True, text=True, timeout=600, cwd=user,
                          preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert done.returncode == 130, done.stdout + done.stderr
    summary = json.loads((user / "fleet" / "summary.json").read_text())
    assert summary["outcome"] == "interrupted" and summary["begin_s"] == 0.0
    assert abs(summary["sim_time_s"] - 10.0) < 0.15, summary["sim_time_s"]
    assert summary["reason"].startswith(f"Ctrl-C after {summary['sim_time_s']:g} s simulated"), summary["reason"]
    assert "interrupted" in done.stdout


def test_api_run_without_out_uses_the_command_lines_default_folder(user):
    """``api.run`` without ``out=``: the folder ``adrrt run`` would use, under the current folder."""
    from adrrt_sumo import api

    cwd = os.getcwd()
    os.chdir(user)
    try:
        result = api.run("arterial_overtake", planner="sumo", seed=3, set={"duration_s": 5})
        again = api.run("arterial_overtake", planner="sumo", seed=3, set={"duration_s": 5})  # reused, as the CLI does
    finally:
        os.chdir(cwd)
    assert result.folder == Path("results/arterial-overtake-sumo-seed3") == again.folder
    assert (user / result.folder / "summary.json").is_file() and result.summary.seed == 3
    assert result.summary.outcome == "timeout" and result.code == 1  # 5 s: not arrived
    assert api.read_run(user / result.folder).code == result.code  # read back, the same exit code


def test_fixed_time_lights_give_every_link_a_green_as_sumo_runs_them(tmp_path):
    """bs3d's light has four programs switched by hand, each leaving one approach red for good: the
    fixed-time copy of the running one joins the phases of the others that serve it (run by SUMO itself:
    its switch states over two cycles)."""
    import subprocess

    from adrrt_sumo.sumo_home import sumo_binary

    net = GAME / "bs3d" / "bs.net.xml"
    lights = tmp_path / "fixed.add.xml"
    assert write_fixed_time_lights(net, lights) == 1
    states = tmp_path / "states.xml"
    (tmp_path / "save.add.xml").write_text(f'<additional><timedEvent type="SaveTLSStates" dest="{states}"/>'
                                           '</additional>')
    done = subprocess.run([str(sumo_binary("sumo")), "-n", str(net), "-a", f"{lights},{tmp_path / 'save.add.xml'}",
                           "--end", "200", "--no-step-log"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    seen = [s.get("state") for s in ET.parse(states).getroot().iter("tlsState")]
    assert seen and all(any(st[i] in "Gg" for st in seen) for i in range(len(seen[0]))), set(seen)
