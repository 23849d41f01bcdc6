"""The package as a user installs it: a wheel built from this checkout, installed into a fresh virtual
environment, finds its networks and scenarios (they ship inside it) and runs from a folder that is not
the checkout.

The fresh environment takes its dependencies (SUMO's wheels, numpy, ...) from the test environment's
site-packages through a path file, so that the test does not download them again; a path file does not
run that folder's own path files, so the checkout's editable install stays invisible and the package
imported is the wheel's (checked)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_installs_and_runs_outside_the_checkout(tmp_path):
    wheels = tmp_path / "wheels"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(ROOT)],
                           capture_output=True, text=True, timeout=600)
    assert build.returncode == 0, build.stderr
    (wheel,) = wheels.glob("adrrt_sumo-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=300)
    py = venv / "bin" / "python"
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    (site / "test_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q",
                              str(wheel)], capture_output=True, text=True, timeout=600)
    assert install.returncode == 0, install.stderr
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ADRRT_NETS_DIR")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"

    def adrrt(*args):
        return subprocess.run([str(venv / "bin" / "adrrt"), *args], capture_output=True, text=True, cwd=work,
                              env=env, timeout=900)

    where = subprocess.run([str(py), "-c", "import adrrt_sumo; print(adrrt_sumo.__file__)"], capture_output=True,
                           text=True, cwd=work, env=env, check=True).stdout.strip()
    assert Path(where).resolve().is_relative_to(venv.resolve()), where  # the wheel's package, not the checkout's
    nets = adrrt("nets")
    assert nets.returncode == 0 and "arterial" in nets.stdout and "grid" in nets.stdout, nets.stdout + nets.stderr
    route = adrrt("route", "--net", "arterial", "--from", "W_J1", "--to", "J2_E", "--json")
    assert route.returncode == 0, route.stderr
    assert json.loads(route.stdout)["edges"][0] == "W_J1"
    scenario = Path(where).parent / "_data" / "scenarios" / "arterial_left_turn.toml"
    # SUMO's driver: the wheel's packaging is under test, not the planner (whose first run compiles)
    run = adrrt("run", str(scenario), "--planner", "sumo", "--out", str(work / "run"), "--set", "duration_s=8.0")
    assert run.returncode in (0, 1), run.stdout + run.stderr  # 8 s is too short to arrive: 1, not a crash
    summary = json.loads((work / "run" / "summary.json").read_text())
    assert summary["outcome"] == "timeout" and (work / "run" / "tripinfo.xml").is_file()
