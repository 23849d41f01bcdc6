"""One SUMO simulation, always closed, also on errors: through libsumo (in process, one per process), or
through TraCI (a SUMO or sumo-gui process), the same loop either way."""

from __future__ import annotations

import logging
import os
from pathlib import Path

import libsumo

from adrrt_sumo.errors import SimulationError
from adrrt_sumo.sumo_home import sumo_binary, sumo_environ

__all__ = ["SumoSession", "start_sumo", "progress_label"]

log = logging.getLogger(__name__)

SSM_TTC_S = 10.0  # SSM conflicts are recorded below this time to collision (SUMO's default 3 s misses most)
GUI_WINDOW_SIZE = "1280,800"  # sumo-gui's window (its default, 800x600, shows the grid as a stamp)
GUI_ZOOM_PERCENT = 800.0  # sumo-gui's zoom while it follows the ego: a junction and its approaches in view


def start_sumo(traci, args: list[str]) -> None:
    """``traci.start(args)`` with what the TraCI client prints while it waits for SUMO's port (" Retrying
    in 1 seconds") sent to the log, not to stdout (which a user's script may parse)."""
    import contextlib
    import io

    said = io.StringIO()
    try:
        with contextlib.redirect_stdout(said):
            traci.start(args)
    finally:
        if said.getvalue().strip():
            log.debug("while SUMO started: %s", " ".join(said.getvalue().split()))


def _output_args(outputs_dir: Path | None, ssm_vehicles: tuple[str, ...] | str, fcd_path: Path | None,
                 fcd_vehicles: tuple[str, ...], fcd_radius_m: float) -> list[str]:
    """SUMO's options for the run's outputs: tripinfo, collisions, statistics and SSM in ``outputs_dir``
    (SSM on ``ssm_vehicles``, ``"all"``: every vehicle), FCD to ``fcd_path`` (of ``fcd_vehicles`` and,
    with a radius, the ones around them)."""
    args: list[str] = []
    if outputs_dir is not None:
        args += ["--tripinfo-output", str(outputs_dir / "tripinfo.xml"),
                 "--tripinfo-output.write-unfinished", "true",
                 "--collision-output", str(outputs_dir / "collisions.xml"),
                 "--statistic-output", str(outputs_dir / "statistics.xml")]
        if ssm_vehicles:
            args += ["--device.ssm.probability", "1", "--device.ssm.deterministic", "true"] \
                if ssm_vehicles == "all" else ["--device.ssm.explicit", ",".join(ssm_vehicles)]
            args += ["--device.ssm.file", str(outputs_dir / "ssm.xml"),
                     "--device.ssm.measures", "TTC DRAC PET SGAP TGAP",
                     "--device.ssm.thresholds", f"{SSM_TTC_S:g} 3.0 2.0 100 10",
                     "--device.ssm.range", "100"]
    if fcd_path is not None:
        args += ["--fcd-output", str(fcd_path)]
        if fcd_vehicles:  # only these vehicles (and, with a radius, the ones around them)
            args += ["--device.fcd.explicit", ",".join(fcd_vehicles)]
            if fcd_radius_m > 0:
                args += ["--device.fcd.radius", f"{fcd_radius_m:g}"]
    return args


def progress_label(begin_s: float) -> str:
    """The progress bar's label: the bar counts simulated seconds from the run's begin, which it names
    when the run begins later than 0 s.

    >>> progress_label(0.0), progress_label(54000.0)
    ('simulated', 'simulated since 54000 s')
    """
    return "simulated" if not begin_s else f"simulated since {begin_s:g} s"


class SumoSession:
    """``with SumoSession(...) as session:`` starts SUMO through libsumo with the options the closed
    loop needs (collisions reported and not teleported, junction collisions checked, minGap not counted,
    the sublane model so a lateral offset survives) and closes it on exit.

    ``session.traci`` is the libsumo module itself, or with ``interface="traci"`` / ``"gui"`` the TraCI
    client driving a ``sumo`` / ``sumo-gui`` process (the same API), for the other objects of
    ``adrrt_sumo.sim``.
    """

    traci = libsumo

    def __init__(self, net_path: Path, *, route_files: list[Path] = (), step_length_s: float = 0.1, seed: int = 1,
                 fcd_path: Path | None = None, fcd_vehicles: tuple[str, ...] = (), fcd_radius_m: float = 0.0,
                 lateral_resolution_m: float | None = 0.8, end_s: float | None = None,
                 config_path: Path | None = None, additional_files: list[Path] = (), extra_args: list[str] = (),
                 outputs_dir: Path | None = None, ssm_vehicles: tuple[str, ...] | str = (), demand_scale: float = 1.0,
                 interface: str = "libsumo") -> None:
        """Without ``config_path``: our own scenario, with the loop's defaults for all traffic (no
        teleports, no warnings, actions every step). With it: the user's ``.sumocfg`` as SUMO reads it,
        ``extra_args`` (``sumo_config.loop_options``) after it. ``outputs_dir``: SUMO's tripinfo,
        collision and statistics outputs there, and the SSM device on ``ssm_vehicles`` (``"all"``: on
        every vehicle)."""
        if interface not in ("libsumo", "traci", "gui"):
            raise ValueError(f"interface {interface!r}")
        self.interface = interface
        if interface != "libsumo":
            import traci

            self.traci = traci
        self.args = [str(sumo_binary("sumo-gui" if interface == "gui" else "sumo"))]
        if interface == "gui":
            self.args += ["--start", "true", "--quit-on-end", "true", "--window-size", GUI_WINDOW_SIZE]
        if config_path is not None:
            self.args += ["-c", str(config_path)]
        self.args += ["-n", str(net_path), "--step-length", f"{step_length_s:g}", "--seed", str(seed),
                      "--no-step-log", "true", "--collision.action", "warn", "--collision.check-junctions", "true",
                      "--collision.mingap-factor", "0"]
        if config_path is None:
            self.args += ["--no-warnings", "true", "--time-to-teleport", "-1",
                          "--default.action-step-length", f"{step_length_s:g}"]
        if lateral_resolution_m is not None:
            self.args += ["--lateral-resolution", f"{lateral_resolution_m:g}"]
        self.args += list(extra_args)
        if demand_scale != 1.0:
            self.args += ["--scale", f"{demand_scale:g}"]
        if route_files:
            self.args += ["-r", ",".join(str(p) for p in route_files)]
        if additional_files:
            self.args += ["-a", ",".join(str(p) for p in additional_files)]
        self.args += _output_args(outputs_dir, ssm_vehicles, fcd_path, fcd_vehicles, fcd_radius_m)
        if end_s is not None:
            self.args += ["--end", f"{end_s:g}"]
        self._open = False
        self._end_s = end_s
        self._bar = None

    def _start_progress(self) -> None:
        """A bar of simulated time on stderr, for a run that lasts (shown after 3 s), and only when stderr
        is a terminal: never in a log, a pipe or the stdout a script parses."""
        import sys

        if self._end_s is None or not sys.stderr.isatty() or os.environ.get("ADRRT_NO_PROGRESS"):
            return
        try:
            from tqdm import tqdm
        except ImportError:
            return
        begin = self.time_s()
        self._bar = tqdm(total=round(self._end_s - begin, 1), initial=0, unit="s", unit_scale=False, delay=3.0,
                         desc=progress_label(begin), file=sys.stderr, leave=False, dynamic_ncols=True,
                         bar_format="{desc} {n:.0f}/{total:.0f} s |{bar}| {elapsed}<{remaining}")
        self._bar_t = begin

    def __enter__(self):
        for key, value in sumo_environ().items():
            os.environ.setdefault(key, value)
        log.info("starting SUMO: %s", " ".join(self.args))
        try:
            start_sumo(self.traci, self.args)
        except (self.traci.TraCIException, self.traci.FatalTraCIError) as exc:
            raise SimulationError(f"SUMO did not start: {exc}") from None
        self._open = True
        self._start_progress()
        return self

    def __exit__(self, *exc) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        if self._open:
            try:
                self.traci.close()
            except (self.traci.TraCIException, self.traci.FatalTraCIError):
                pass
            self._open = False

    def step(self) -> float:
        """Advance one step; the simulation time (s) after it."""
        self.traci.simulationStep()
        t = self.traci.simulation.getTime()
        if self._bar is not None and t - self._bar_t >= 1.0:  # a second of simulated time at a time
            self._bar.update(round(t - self._bar_t, 3))
            self._bar_t = t
        return t

    def follow_in_gui(self, vehicle_id: str, zoom_percent: float = GUI_ZOOM_PERCENT) -> None:
        """In sumo-gui (``interface="gui"``): its view tracks the vehicle, zoomed in to see it and its
        neighbours (elsewhere nothing). The user can stop tracking from the vehicle's context menu."""
        if self.interface != "gui":
            return
        try:
            view = self.traci.gui.DEFAULT_VIEW
            self.traci.gui.trackVehicle(view, vehicle_id)
            self.traci.gui.setZoom(view, zoom_percent)
        except (self.traci.TraCIException, self.traci.FatalTraCIError) as exc:
            log.warning("sumo-gui does not follow %s: %s", vehicle_id, exc)

    def time_s(self) -> float:
        return self.traci.simulation.getTime()

    def collisions(self):
        """This step's collisions (SUMO repeats one every step while the overlap lasts)."""
        return self.traci.simulation.getCollisions()

    def vehicle_count(self) -> int:
        return self.traci.vehicle.getIDCount()

    def long_light_phases(self, tls_ids, longer_than_s: float) -> list[tuple[str, int, float, str]]:
        """(light, phase index, duration s, state) of each phase of the lights' running programs that lasts
        longer than ``longer_than_s`` (the game networks' lights hold one phase for 1,000-10,000 s)."""
        out = []
        for tls in dict.fromkeys(tls_ids):
            try:
                program = self.traci.trafficlight.getProgram(tls)
                logics = self.traci.trafficlight.getAllProgramLogics(tls)
            except self.traci.TraCIException:
                continue
            for logic in logics:
                if logic.programID != program:
                    continue
                for k, phase in enumerate(logic.phases):
                    if phase.duration > longer_than_s:
                        out.append((tls, k, float(phase.duration), phase.state))
        return out
