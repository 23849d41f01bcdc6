"""Closed-loop scenarios: a TOML file, validated once, into frozen dataclasses.

Format (every key but ``net``, ``ego.from`` and ``ego.to`` has a default)::

    name = "arterial-slow-and-stopped"
    description = "..."
    net = "arterial"                 # index name or .net.xml path (relative to the file)
    step_length_s = 0.1
    duration_s = 150.0               # when the run ends, on SUMO's clock (s): a length for a scenario that
                                     # begins at 0; a .sumocfg that begins later (fokr_bs_demo: 54000) ends at
                                     # duration_s = 54060 for a minute
    seed = 1                         # SUMO's and the traffic generator's seed (``--seed`` overrides)
    lights = "auto"                  # "auto": fixed-time copies of programs that hold a phase > 300 s;
                                     # "fixed": of every light's; "as-is" (sim/lights.py; ``--lights``)

    [ego]
    from = "W_J1"                    # edge id, lane id or "x,y" (as for `adrrt route`)
    to = "J2_E"
    depart_s = 2.0                   # when the ego enters
    depart_speed_mps = 8.0
    length_m = 4.5
    width_m = 1.8
    max_speed_mps = 13.89
    max_accel_mps2 = 2.0
    comfort_decel_mps2 = 3.0
    max_lat_accel_mps2 = 2.5
    min_turn_radius_m = 5.0

    [traffic]                        # background traffic (randomTrips), seeded
    density_veh_per_h_per_km = 0.0   # insertion density; 0: none
    end_s = 150.0

    [[vehicles]]                     # scripted vehicles (slow or stopped ones)
    id = "slow"
    route = ["W_J1", "J1_J2"]
    depart_s = 0.0
    depart_lane = 1
    depart_pos_m = 60.0
    max_speed_mps = 4.0              # a slow vehicle
    stop_lane = 1                    # optional: stop on the first route edge ...
    stop_pos_m = 120.0               # ... at this position, for stop_duration_s
    stop_duration_s = 1000.0

    [automated]                      # optional: a share of the traffic driven by our planner (sim.fleet)
    share = 0.2                      # this fraction of the demand's vehicles (drawn with the seed; a flow's
                                     # vehicles each with this probability), or: count = 5 (the first 5 to depart)
    vtype = "passenger_av"           # optional: only vehicles of this vType
    route_file = "background.rou.xml"  # optional: only vehicles of this route file (its name)
    vclass = "passenger"             # only vehicles of this vehicle class (a car's turning radius)
    max_lat_accel_mps2 = 2.5         # their limits (their size, acceleration and top speed: their vType's)
    min_turn_radius_m = 5.0
    routes = "astar"                 # its own A* route between its route's ends, or "demand": the route it
                                     # has (the same trip as without automation: the driving compared alone)
    # a scenario with [automated] has no [ego]: the automated vehicles are the egos

    [planner]
    name = "ad-rrt-star"             # or "rrt-star"
    replan_hz = 5.0                  # with replan = "clock" (the default): replan at this rate, or when blocked
    replan = "clock"                 # or "on-change": when a vehicle is newly in the way, the planned
                                     # stretch runs short, or 1 s passed (decision.replan.OnChange)
    max_samples = 1000               # per plan: the cap that normally ends a plan (reproducible)
    samples_after_first = 150        # per plan: refinement samples once a path is found
    time_budget_s = 0.05             # per plan: a ceiling in case the cap is slow to reach
    lookahead_m = 35.0
    perception_radius_m = 80.0
    prediction_horizon_s = 1.0

``spec`` holds the dataclasses (each checked when it is made), ``loading`` the reading of the file.
"""

from adrrt_sumo.scenario.loading import TOP_KEYS, apply_overrides, load_scenario, parse_override, scenario_from_dict
from adrrt_sumo.scenario.spec import (DURATION_MAX_S, LIGHTS_MODES, RESERVED_IDS, SEED_MAX, STEP_LENGTH_RANGE_S,
                                      AutomatedSpec, EgoSpec, PlannerSpec, Scenario, ScriptedVehicle, SumoInput,
                                      TrafficSpec, draw_uniform)

__all__ = ["EgoSpec", "AutomatedSpec", "draw_uniform", "TrafficSpec", "ScriptedVehicle", "PlannerSpec", "SumoInput",
           "Scenario", "load_scenario", "scenario_from_dict", "parse_override", "apply_overrides", "SEED_MAX",
           "STEP_LENGTH_RANGE_S", "DURATION_MAX_S", "RESERVED_IDS", "LIGHTS_MODES", "TOP_KEYS"]
