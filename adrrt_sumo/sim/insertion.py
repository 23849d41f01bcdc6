"""Why a vehicle was never inserted. SUMO keeps a vehicle it cannot insert yet (its departure lane
full, a queue behind a red reaching its departure position) among its pending vehicles and tries
again every step, until the run ends or ``max-depart-delay`` drops it; the loop waits the same way.
"""

from __future__ import annotations

__all__ = ["never_inserted_reason"]


def never_inserted_reason(traci, vehicle_id: str, depart_s: float, end_s: float, first_edge: str | None) -> str:
    """One line: why ``vehicle_id`` (due at ``depart_s``) was not in the network by ``end_s``."""
    if depart_s > end_s:
        return f"the ego was never inserted: it departs at {depart_s:g} s, past the run's end ({end_s:g} s)"
    try:
        pending = vehicle_id in traci.simulation.getPendingVehicles()
    except traci.TraCIException:
        pending = False
    if pending:
        where = ""
        if first_edge:
            try:
                n = traci.edge.getLastStepVehicleNumber(first_edge)
                halting = traci.edge.getLastStepHaltingNumber(first_edge)
                where = f" on {first_edge} ({n} vehicles there at the end, {halting} of them standing)"
            except traci.TraCIException:
                pass
        return (f"the ego was never inserted: its departure lane was full{where}; SUMO tried every step from "
                f"{depart_s:g} s to {end_s:g} s")
    return (f"the ego was never inserted: SUMO dropped it before {end_s:g} s (its departure was due at "
            f"{depart_s:g} s; max-depart-delay or an insertion error, see SUMO's warnings)")
