"""SUMO's own outputs of a run, read back for the summary: the SSM device's conflicts on the ego (TTC,
DRAC, PET and the spacing gap to its leader, one definition for every driver) and the ego's tripinfo."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

__all__ = ["SsmSummary", "read_ssm", "TripInfo", "read_tripinfo", "read_all_tripinfos", "read_teleports",
           "read_ssm_conflicts"]


# SUMO's SSM encounter types (MSDevice_SSM::EncounterType) as the summary names them; "ego" is the
# vehicle carrying the device
ENCOUNTER_TYPES = {0: "no conflict ahead", 1: "following", 2: "following (ego behind)", 3: "following (ego ahead)",
                   4: "on adjacent lanes", 5: "merging", 6: "merging (ego ahead)", 7: "merging (ego behind)",
                   8: "merging (adjacent lanes)", 9: "crossing", 10: "crossing (ego ahead)",
                   11: "crossing (ego behind)", 12: "ego entered the conflict area",
                   13: "foe entered the conflict area", 14: "ego left the conflict area",
                   15: "foe left the conflict area"}


@dataclass(frozen=True)
class SsmSummary:
    """Over a run: conflicts recorded (TTC under the device's threshold, or DRAC / PET over theirs), the
    lowest TTC (s) and PET (s), the highest DRAC (m/s^2), the lowest spacing gap to the leader (m, front
    bumper to rear bumper); None where SUMO measured nothing. The lowest TTC and the lowest gap are two
    different measures, in general of two different pairs at two different times: TTC over every
    conflict (following, merging or crossing, any foe within the device's range), the gap to the
    leader in the ego's lane only (whether or not it was closing in); each names its foe and time."""

    conflicts: int
    min_ttc_s: float | None
    max_drac_mps2: float | None
    min_pet_s: float | None
    min_gap_m: float | None
    min_ttc_foe: str | None = None
    min_ttc_time_s: float | None = None
    min_ttc_encounter: str | None = None  # ``ENCOUNTER_TYPES``' name of the conflict's type then
    min_gap_leader: str | None = None
    min_gap_time_s: float | None = None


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
    gap_at = [(v, g.get("time"), g.get("leader")) for g in root.iter("minSGAP") if (v := _value(g)) is not None]
    gaps += [v for v, *_ in gap_at]
    ttcs = [(v, c) for c in conflicts if (v := _value(c.find("minTTC"))) is not None]
    worst = min(ttcs, key=lambda vc: vc[0], default=None)
    at_gap = min(gap_at, key=lambda g: g[0], default=None)
    encounter = None
    if worst is not None:
        code = worst[1].find("minTTC").get("type", "")
        encounter = ENCOUNTER_TYPES.get(int(code), f"type {code}") if code.isdigit() else None
    return SsmSummary(
        conflicts=len(conflicts),
        min_ttc_s=extreme((v for v, _ in ttcs), min),
        max_drac_mps2=extreme((_value(c.find("maxDRAC")) for c in conflicts), max),
        min_pet_s=extreme((_value(c.find("PET")) for c in conflicts), min),
        min_gap_m=extreme(gaps, min),
        min_ttc_foe=worst[1].get("foe") if worst else None,
        min_ttc_time_s=_time(worst[1].find("minTTC").get("time")) if worst else None,
        min_ttc_encounter=encounter,
        min_gap_leader=at_gap[2] if at_gap and extreme(gaps, min) == round(at_gap[0], 3) else None,
        min_gap_time_s=_time(at_gap[1]) if at_gap and extreme(gaps, min) == round(at_gap[0], 3) else None,
    )


def _time(text: str | None) -> float | None:
    try:
        return round(float(text), 3) if text is not None else None
    except ValueError:
        return None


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
