"""The markdown report of ``analysis/bench_takeovers.py``: totals per driver and per scenario, one line per
trip, the trips over 1.5x SUMO's driver's time and every failure of ours, from the rows of its CSV."""

from __future__ import annotations

import statistics
from pathlib import Path

__all__ = ["write_report", "numeric", "comparable"]

COUNTS = ("collisions_sumo", "collisions_own", "ssm_under_1_5", "ego_ebrake", "ego_ebrake_handback",
          "foe_ebrake_by_ego", "foe_ebrake_all", "foe_yields", "foe_yields_to_ego_without_priority")
SLOW_RATIO = 1.5


def _num(v):
    if v in (None, "", "None", "nan"):
        return None
    if v in ("True", "False"):
        return v == "True"
    try:
        f = float(v)
    except (TypeError, ValueError):
        return v
    return int(f) if f.is_integer() and "." not in str(v) else f


def numeric(rows: list[dict]) -> list[dict]:
    """The CSV's rows with numbers and booleans as such."""
    return [{k: _num(v) for k, v in r.items()} for r in rows]


def comparable(r: dict) -> bool:
    """Both drivers arrived, and ours was not put elsewhere by SUMO's mapping (then the trips differ)."""
    return bool(r["ours_arrived"] and r["sumo_arrived"] and not r["ours_jumped"] and r["sumo_travel_time_s"])


def ratio(r: dict) -> float | None:
    return r["ours_travel_time_s"] / r["sumo_travel_time_s"] if comparable(r) else None


def _fmt(v, digits=1) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def totals(rows: list[dict]) -> list[str]:
    lines = ["| trips | driver | arrived | collisions SUMO / ours | SSM TTC < 1.5 s | ego emergency braking (SUMO's "
             "warnings; at hand-back) | ego braking > decel (s) | SUMO cars' emergency braking: in conflict with "
             "the ego / all | foes that yielded to the ego (of them with priority over it) | travel time median "
             "x SUMO's | over 1.5x |", "|" + "---|" * 11]
    for tag, name in (("ours", "AD-RRT*"), ("sumo", "SUMO")):
        s = {k: sum(r[f"{tag}_{k}"] or 0 for r in rows) for k in COUNTS}
        ratios = [x for r in rows if (x := ratio(r)) is not None]
        med = f"{statistics.median(ratios):.2f} ({len(ratios)} trips)" if ratios and tag == "ours" else \
            ("1.00" if ratios else "-")
        slow = sum(1 for x in ratios if x > SLOW_RATIO) if tag == "ours" else "-"
        lines.append(f"| {len(rows)} | {name} | {sum(bool(r[f'{tag}_arrived']) for r in rows)} | "
                     f"{s['collisions_sumo']} / {s['collisions_own']} | {s['ssm_under_1_5']} | {s['ego_ebrake']}; "
                     f"{s['ego_ebrake_handback']} | {sum(r[f'{tag}_ego_hard_brake_s'] or 0 for r in rows):.1f} | "
                     f"{s['foe_ebrake_by_ego']} / {s['foe_ebrake_all']} | {s['foe_yields']} "
                     f"({s['foe_yields_to_ego_without_priority']}) | {med} | {slow} |")
    return lines


def per_trip(rows: list[dict]) -> list[str]:
    lines = ["| scenario | seed | vehicle | depart s | outcome ours / SUMO | travel s ours / SUMO (x) | distance m "
             "ours / SUMO | collisions S/O ours; SUMO | TTC<1.5 | ego e-brake (hand-back) | brake>decel s | "
             "foes' e-brake by ego (all) | yields (w/o priority) | ego's largest step m |", "|" + "---|" * 14]
    for r in rows:
        x = ratio(r)

        def pair(k, digits=1):
            return f"{_fmt(r['ours_' + k], digits)} / {_fmt(r['sumo_' + k], digits)}"
        lines.append(
            f"| {r['scenario']} | {r['seed']} | {r['vehicle']} | {r['depart_s']:g} | {pair('outcome')} | "
            f"{pair('travel_time_s')}{f' ({x:.2f})' if x is not None else ''} | {pair('distance_m', 0)} | "
            f"{r['ours_collisions_sumo']}/{r['ours_collisions_own']}; {r['sumo_collisions_sumo']}/"
            f"{r['sumo_collisions_own']} | {pair('ssm_under_1_5')} | {r['ours_ego_ebrake']} ({r['ours_ego_ebrake_handback']})"
            f" / {r['sumo_ego_ebrake']} ({r['sumo_ego_ebrake_handback']}) | {pair('ego_hard_brake_s')} | "
            f"{r['ours_foe_ebrake_by_ego']} ({r['ours_foe_ebrake_all']}) / {r['sumo_foe_ebrake_by_ego']} "
            f"({r['sumo_foe_ebrake_all']}) | {r['ours_foe_yields']} ({r['ours_foe_yields_to_ego_without_priority']}) / "
            f"{r['sumo_foe_yields']} ({r['sumo_foe_yields_to_ego_without_priority']}) | "
            f"{pair('ego_max_step_m')}{' **jumped**' if r['ours_jumped'] else ''} |")
    return lines


def explanations(out: Path) -> dict[str, dict]:
    """What a row cannot say: trips analysed by hand, from ``explained.toml`` beside the report (keys
    ``"scenario vehicle seed"``; ``why``: the cause found, ``at``: the commit it was analysed at)."""
    import tomllib

    path = out / "explained.toml"
    return tomllib.loads(path.read_text()) if path.exists() else {}


def failures(rows: list[dict], explained: dict[str, dict] | None = None) -> list[str]:
    """Every trip where ours collided, did not arrive, was put elsewhere, braked in an emergency or made a
    SUMO car do so, or took over 1.5x SUMO's time: what the row says, and the cause where one was
    analysed (``explained``)."""
    explained = explained or {}
    out = []
    for r in rows:
        what = []
        if r["ours_collisions_sumo"] or r["ours_collisions_own"]:
            what.append(f"collision (SUMO {r['ours_collisions_sumo']}, ours {r['ours_collisions_own']})")
        if not r["ours_arrived"]:
            what.append(f"{r['ours_outcome']}: {r['ours_reason']}")
        if r["ours_jumped"]:
            what.append(f"the ego moved {r['ours_ego_max_step_m']:g} m in one step in SUMO's view (its trip then "
                        f"differs from SUMO's driver's: {r['ours_distance_m']:g} m against {r['sumo_distance_m']:g} m)")
        if r["ours_ssm_under_1_5"]:
            what.append(f"{r['ours_ssm_under_1_5']} SSM conflict(s) under {1.5:g} s (lowest TTC {r['ours_min_ttc_s']:g} s; "
                        f"SUMO's driver: {r['sumo_ssm_under_1_5']})")
        if r["ours_ego_ebrake"]:
            what.append(f"SUMO logged {r['ours_ego_ebrake']} emergency braking(s) of the ego (it drove "
                        f"{r['ours_ego_hard_brake_s']:g} s braking harder than its decel)")
        if r["ours_foe_ebrake_by_ego"] > r["sumo_foe_ebrake_by_ego"]:
            what.append(f"{r['ours_foe_ebrake_by_ego']} emergency braking(s) of SUMO cars in conflict with the ego "
                        f"(SUMO's driver: {r['sumo_foe_ebrake_by_ego']})")
        if (x := ratio(r)) is not None and x > SLOW_RATIO:
            what.append(f"{x:.2f}x SUMO's time ({r['ours_travel_time_s']:g} s against {r['sumo_travel_time_s']:g} s)")
        if not r["sumo_arrived"]:
            what.append(f"(SUMO's driver: {r['sumo_outcome']}: {r['sumo_reason']})")
        if what:
            out.append(f"- {r['scenario']} {r['vehicle']} seed {r['seed']} (departs {r['depart_s']:g} s): "
                       + "; ".join(what))
            known = explained.get(f"{r['scenario']} {r['vehicle']} {r['seed']}")
            if known:
                out.append(f"  - analysed at {known.get('at', '?')}: {known['why']}")
    return out


def targets(rows: list[dict]) -> list[str]:
    """Issue 24's targets for this benchmark, each met or not on the rows so far."""
    def total(tag, k):
        return sum(r[f"{tag}_{k}"] or 0 for r in rows)

    ratios = [x for r in rows if (x := ratio(r)) is not None]
    med = statistics.median(ratios) if ratios else None
    checks = [("0 collisions of ours by either check", total("ours", "collisions_sumo") + total("ours", "collisions_own")
               == 0, f"SUMO's {total('ours', 'collisions_sumo')}, ours {total('ours', 'collisions_own')}"),
              ("our SSM conflicts under 1.5 s no more than SUMO's driver's", total("ours", "ssm_under_1_5")
               <= total("sumo", "ssm_under_1_5"), f"{total('ours', 'ssm_under_1_5')} against "
               f"{total('sumo', 'ssm_under_1_5')}"),
              ("emergency braking of SUMO's cars we cause no more than SUMO's driver does",
               total("ours", "foe_ebrake_by_ego") <= total("sumo", "foe_ebrake_by_ego"),
               f"{total('ours', 'foe_ebrake_by_ego')} against {total('sumo', 'foe_ebrake_by_ego')}"),
              ("median travel time at most 1.10x SUMO's driver's", med is not None and med <= 1.10,
               "-" if med is None else f"{med:.2f}x over {len(ratios)} comparable trips")]
    return [f"- {'met' if ok else '**not met**'}: {what} ({detail})" for what, ok, detail in checks]


def write_report(out: Path, raw_rows: list[dict], meta: dict, planned: int | None) -> None:
    rows = numeric(raw_rows)
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    lines = ["# Takeovers in the SUMO wheel's calibrated scenarios (analysis/bench_takeovers.py)", "",
             f"Machine: {meta['machine']}  ", f"Commit: {meta['commit']}  ", f"Command: `{meta['command']}`  ",
             f"Seeds: {', '.join(map(str, meta['seeds']))}; {meta['per_seed']} vehicle(s) per scenario and seed; "
             f"scenarios: {', '.join(meta['scenarios'])}  ",
             f"Trips finished: {len(rows)}" + (f" of {planned} planned" if planned else ""), "",
             "Each trip: a vehicle of the scenario's own demand, taken over at its departure and driven by our "
             "driver (AD-RRT*) and by SUMO's (same vehicle, same seed); the rule that picks the vehicles and what "
             "each column measures are in the docstrings of analysis/bench_takeovers.py and "
             "analysis/takeover_measures.py. Travel times are compared where both arrived and SUMO never saw our "
             "ego move farther in one step than it can drive (otherwise the two trips differ). SUMO's "
             "emergency-braking warnings about our ego are computed on SUMO's view of the moved vehicle's speed "
             "(from the lane positions its poses are mapped to); the braking the ego drove is the column beside "
             "them (time braking harder than its vType's decel, from the written poses' speeds). Yields are "
             "counted at junctions without a traffic light only.", "",
             "## In total", "", *totals(rows), "", "Issue 24's targets:", "", *targets(rows), ""]
    for name in scenarios:
        lines += [f"### {name}", "", *totals([r for r in rows if r["scenario"] == name]), ""]
    lines += ["## Trips of ours that failed or were slow (over 1.5x SUMO's time)", ""]
    lines += failures(rows, explanations(out)) or ["none"]
    lines += ["", "## Per trip", "", *per_trip(rows), ""]
    (out / "takeovers.md").write_text("\n".join(lines) + "\n")
