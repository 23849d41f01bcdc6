"""The options the closed loop adds to a user's SUMO configuration (what it needs, where the outputs
go), and the configuration files a run writes: the copy SUMO starts from, the replay's ``run.sumocfg``.

SUMO is started with ``-c FILE`` and the loop's options after it (the command line wins over the file),
so everything the file says that the loop does not need to change (demand, additional files, routing,
junction and lane-change models) runs exactly as the user set it.
"""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from pathlib import Path

from adrrt_sumo.errors import ScenarioError
from adrrt_sumo.sumo_config.sumocfg import SumoConfig, parse_xml, read_sumocfg

__all__ = ["LOOP_NEEDS", "SESSION_OPTIONS", "output_options", "redirect_additional_outputs", "loop_options",
           "write_run_config", "runnable_config"]

# what the loop cannot run without: SUMO must report collisions and leave the vehicles where they are,
# and check them inside junctions too (an option the user set to anything else is an error)
LOOP_NEEDS = {"collision.action": "warn", "collision.check-junctions": "true"}
# options the session sets itself (from the scenario, or as the run's outputs): a scenario's sumo_options
# may not set them, a .sumocfg's value is replaced
SESSION_OPTIONS = {"net-file": "net", "step-length": "step_length_s", "seed": "--seed", "end": "duration_s",
                   "route-files": "route_files", "additional-files": "additional_files", "no-step-log": None,
                   "collision.mingap-factor": None, "tripinfo-output": None, "tripinfo-output.write-unfinished": None,
                   "collision-output": None, "statistic-output": None, "fcd-output": None,
                   "device.fcd.explicit": None, "device.fcd.radius": None, "device.ssm.explicit": None,
                   "device.ssm.file": None, "device.ssm.measures": None, "device.ssm.thresholds": None,
                   "device.ssm.range": None, "scale": "demand_scale"}
# options whose value is a file SUMO writes: redirected into the run folder
_OUTPUT_SUFFIXES = ("-output", "-output.file", "-log", ".file")
_OUTPUT_NAMES = {"log", "message-log", "error-log", "log-file"}
# additional-file elements whose attribute names a file SUMO writes (detectors, edge/lane data, probes)
_ADDITIONAL_OUTPUTS = {
    "file": {"e1Detector", "inductionLoop", "e2Detector", "laneAreaDetector", "e3Detector", "entryExitDetector",
             "instantInductionLoop", "edgeData", "laneData", "edgeRelations", "tazRelations", "routeProbe",
             "vTypeProbe", "multiEntryExitDetector"},
    "dest": {"timedEvent"},
    "output": {"calibrator", "routeProbe"},
}


def output_options(options: dict[str, str]) -> list[str]:
    """The names among ``options`` that make SUMO write a file."""
    out = []
    for name, value in options.items():
        if not value or value.lower() in ("false", "true"):
            continue
        if name in _OUTPUT_NAMES or name.endswith(_OUTPUT_SUFFIXES):
            out.append(name)
    return out


def redirect_additional_outputs(files: tuple[Path, ...], out_dir: Path) -> tuple[list[Path], list[str]]:
    """The additional files to load, with every one that writes outputs (detectors, edgeData, a
    timedEvent's dest...) replaced by a copy in ``out_dir`` whose outputs go to ``out_dir`` (file name
    kept) and whose other relative paths point back to the original's folder; and the outputs moved."""
    loaded, moved = [], []
    for k, f in enumerate(files):
        try:
            tree = parse_xml(f)
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"additional file {f} is not valid XML: {exc}") from None
        changed = False
        for el in tree.getroot().iter():
            if not isinstance(el.tag, str):
                continue
            for attr, value in list(el.attrib.items()):
                if attr in _ADDITIONAL_OUTPUTS and el.tag in _ADDITIONAL_OUTPUTS[attr] and value:
                    # absolute: SUMO resolves a relative path in a file against that file's folder
                    el.set(attr, str((out_dir / Path(value).name).resolve()))
                    moved.append(Path(value).name)
                    changed = True
                elif value and "," not in value and not os.path.isabs(value) and (f.parent / value).is_file():
                    el.set(attr, str((f.parent / value).resolve()))
        if changed:
            name = f.name[:-3] if f.name.endswith(".gz") else f.name  # written uncompressed
            copy = out_dir / f"additional{k}.{name}"
            tree.write(copy, encoding="UTF-8", xml_declaration=True)
            loaded.append(copy)
        else:
            loaded.append(f)
    return loaded, sorted(set(moved))


def loop_options(options: dict[str, str], out_dir: Path, where: str) -> tuple[list[str], list[str]]:
    """(command-line options to add after ``-c``, notes to say) for a user's options: the loop's needs
    added (a user value that contradicts one is a ``ScenarioError``), and every output the user asked
    for written into ``out_dir`` under its own file name instead of next to the configuration."""
    args, notes = [], []
    for name, need in LOOP_NEEDS.items():
        have = options.get(name)
        if have is not None and have.lower() != need:
            raise ScenarioError(f"{where}: option {name}={have!r} cannot be used with the closed loop, which needs "
                                f"{name}={need} (SUMO must report collisions and keep the vehicles)")
        if have is None:  # the session sets it
            notes.append(f"--{name} {need}")
    for name in output_options(options):
        if name in SESSION_OPTIONS:  # the run's own output of that kind replaces it
            continue
        target = out_dir / Path(options[name]).name
        args += [f"--{name}", str(target)]
        notes.append(f"--{name} {target.name} (in the run folder)")
    if options.get("output-prefix"):  # it would be put before the run folder's paths
        args += ["--output-prefix", ""]
        notes.append("--output-prefix '' (outputs go to the run folder)")
    return args, notes


_SHORT = {"-n": "net-file", "-r": "route-files", "-a": "additional-files", "-c": "configuration-file"}
# not part of a replay's configuration: the run's outputs (a replay writes its own) and GUI switches
_NOT_REPLAYED = ("tripinfo-output", "tripinfo-output.write-unfinished", "collision-output", "statistic-output",
                 "fcd-output", "device.fcd.explicit", "device.fcd.radius", "device.ssm.explicit", "device.ssm.file",
                 "device.ssm.measures", "device.ssm.thresholds", "device.ssm.range", "start", "quit-on-end")


def write_run_config(args: list[str], path: Path) -> dict[str, str]:
    """A ``.sumocfg`` of the simulation a run's SUMO command line (``args``, binary first) describes: a
    user's configuration's options merged in (the command line's win, as in SUMO), files in the run
    folder named relative to it, the run's own outputs left out. Returns the options written."""
    options: dict[str, str] = {}
    i = 1
    pairs = []
    while i < len(args):
        name = _SHORT.get(args[i], args[i].lstrip("-"))
        pairs.append((name, args[i + 1]))
        i += 2
    for name, value in pairs:
        if name == "configuration-file":
            cfg = read_sumocfg(value)
            options.update(cfg.options)
            options["net-file"] = str(cfg.net_path)
            options["route-files"] = ",".join(str(p) for p in cfg.route_files)
            options["additional-files"] = ",".join(str(p) for p in cfg.additional_files)
    for name, value in pairs:
        if name != "configuration-file":
            options[name] = value
    for name in _NOT_REPLAYED:
        options.pop(name, None)
    for name in output_options(options):  # anything else the user asked to be written: the replay's own
        options.pop(name, None)
    here = path.parent.resolve()
    for name in ("net-file", "route-files", "additional-files"):
        if options.get(name):
            files = []
            for item in options[name].split(","):
                # the command line's paths are the working folder's; a .sumocfg's are its own folder's
                p = Path(item).resolve()
                files.append(str(p.relative_to(here)) if p.is_relative_to(here) else str(p))
            options[name] = ",".join(files)
        else:
            options.pop(name, None)
    root = ET.Element("configuration")
    for name, value in options.items():
        ET.SubElement(root, name, value=value)
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return options


def runnable_config(cfg: SumoConfig, out_dir: Path, gui: bool) -> Path:
    """The user's configuration as the loop starts it: without a GUI, a copy in ``out_dir`` without its
    ``gui_only`` section (``sumo`` refuses some of its options, e.g. bs3d's ``osg-view``), every relative
    path in it pointing back to the original's folder; with one, the file itself."""
    if gui:
        return cfg.path
    tree = parse_xml(cfg.path)
    root = tree.getroot()
    for section in list(root):
        if section.tag == "gui_only":
            root.remove(section)
    here = cfg.path.parent
    for section in root:
        for opt in section:
            value = opt.get("value")
            if not value or opt.tag.endswith(("-output", "-log")) or opt.tag in _OUTPUT_NAMES:
                continue
            items = [s.strip() for s in value.split(",")]
            if items and all(s and not os.path.isabs(s) and (here / s).exists() for s in items):
                opt.set("value", ",".join(str((here / s).resolve()) for s in items))
    copy = out_dir / "user.sumocfg"
    tree.write(copy, encoding="UTF-8", xml_declaration=True)
    return copy
