"""SUMO's own outputs of a run, read back for the summary: the SSM device's conflicts on the ego (TTC,
DRAC, PET and the spacing gap to its leader, one definition for every driver) and the ego's tripinfo."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

__all__ = ["SsmSummary", "read_ssm", "TripInfo", "read_tripinfo", "read_all_tripinfos", "read_teleports",
           "read_ssm_conflicts"]


@dataclass(frozen=True)
class SsmSummary:
    """Over a run: conflicts recorded (TTC under the device's threshold, or DRAC / PET over theirs), the
    lowest TTC (s) and PET (s), the highest DRAC (m/s^2), the lowest spacing gap to the leader (m, front
    bumper to rear bumper); None where SUMO measured nothing."""

    conflicts: int
    min_ttc_s: float | None
    max_drac_mps2: float | None
    min_pet_s: float | None
    min_gap_m: float | None


def _value(el: ET.Element | None) -> float | None:
    if el is None:
        return None
    try:
        v = float(el.get("value", "nan"))
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def extreme(values, pick) -> float | None:
    """``pick`` (min or max) of the values that are not None, to 3 decimals; None when there are none."""
    vals = [v for v in values if v is not None]
    return round(pick(vals), 3) if vals else None


def read_ssm(path: Path) -> SsmSummary | None:
    """The SSM device's file (``--device.ssm.file``), or None when it is missing or unreadable."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return None
    conflicts = root.findall("conflict")
    gaps = []
    for g in root.iter("SGAPSpan"):
        gaps += [float(x) for x in (g.get("values") or "").split() if x not in ("NA", "nan")]
    for g in root.iter("minSGAP"):
        gaps.append(_value(g))
    return SsmSummary(
        conflicts=len(conflicts),
        min_ttc_s=extreme((_value(c.find("minTTC")) for c in conflicts), min),
        max_drac_mps2=extreme((_value(c.find("maxDRAC")) for c in conflicts), max),
        min_pet_s=extreme((_value(c.find("PET")) for c in conflicts), min),
        min_gap_m=extreme(gaps, min),
    )


@dataclass(frozen=True)
class TripInfo:
    """One vehicle's tripinfo: ``arrived`` (SUMO counted it arrived, not vaporized or unfinished), its
    duration (s), routeLength (m), timeLoss (s) and ``vaporized`` (SUMO's reason, empty when arrived)."""

    arrived: bool
    duration_s: float
    route_length_m: float
    time_loss_s: float
    vaporized: str


def read_tripinfo(path: Path, vehicle_id: str) -> TripInfo | None:
    """``vehicle_id``'s tripinfo from a ``--tripinfo-output`` file, or None when it has none."""
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "tripinfo" and el.get("id") == vehicle_id:
                vap = el.get("vaporized", "")
                return TripInfo(arrived=float(el.get("arrival", "-1")) >= 0 and not vap,
                                duration_s=float(el.get("duration", "nan")),
                                route_length_m=float(el.get("routeLength", "nan")),
                                time_loss_s=float(el.get("timeLoss", "nan")), vaporized=vap)
            el.clear()
    except (OSError, ET.ParseError):
        return None
    return None


def read_all_tripinfos(path: Path) -> dict[str, TripInfo]:
    """Every vehicle's tripinfo by id (those still driving at the end too, with ``arrived`` False), or
    an empty dict when the file is missing or unreadable."""
    out: dict[str, TripInfo] = {}
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "tripinfo":
                vap = el.get("vaporized", "")
                out[el.get("id", "")] = TripInfo(arrived=float(el.get("arrival", "-1")) >= 0 and not vap,
                                                 duration_s=float(el.get("duration", "nan")),
                                                 route_length_m=float(el.get("routeLength", "nan")),
                                                 time_loss_s=float(el.get("timeLoss", "nan")), vaporized=vap)
                el.clear()
    except (OSError, ET.ParseError):
        return {}
    return out


def read_teleports(path: Path) -> int | None:
    """Teleports in all (SUMO's ``--statistic-output``), None when the file is missing or unreadable."""
    try:
        el = ET.parse(path).getroot().find("teleports")
    except (OSError, ET.ParseError):
        return None
    return None if el is None else int(el.get("total", "0"))


def read_ssm_conflicts(path: Path) -> list[tuple[str, str, float | None]]:
    """(ego, foe, minimum TTC s or None) of each conflict in an SSM file holding many vehicles' devices
    (``--device.ssm.file``); empty when the file is missing or unreadable."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return []
    return [(c.get("ego", ""), c.get("foe", ""), _value(c.find("minTTC"))) for c in root.iter("conflict")]
