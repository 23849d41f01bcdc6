"""A user's own SUMO scenario: a ``.sumocfg`` read as SUMO reads it, and the options the closed loop
adds to it.

SUMO is started with ``-c FILE`` and the loop's options after it (the command line wins over the file),
so everything the file says that the loop does not need to change (demand, additional files, routing,
junction and lane-change models) runs exactly as the user set it. Paths in the file resolve against the
file's folder, as in SUMO.

``sumocfg`` reads the configuration, ``demand`` the route files, ``options`` holds the loop's options and
the configuration files a run writes, ``lights`` the traffic-light programs.
"""

from adrrt_sumo.sumo_config.demand import Demand, DemandVehicle, FlowSpec, read_demand
from adrrt_sumo.sumo_config.lights import LightPrograms, light_programs, write_fixed_time_lights
from adrrt_sumo.sumo_config.options import (LOOP_NEEDS, SESSION_OPTIONS, loop_options, output_options,
                                            redirect_additional_outputs, runnable_config, write_run_config)
from adrrt_sumo.sumo_config.sumocfg import SumoConfig, open_xml, read_sumocfg

__all__ = ["SumoConfig", "read_sumocfg", "open_xml", "FlowSpec", "LightPrograms", "light_programs",
           "write_fixed_time_lights", "loop_options", "LOOP_NEEDS", "SESSION_OPTIONS", "output_options",
           "redirect_additional_outputs", "Demand", "DemandVehicle", "read_demand",
           "write_run_config", "runnable_config"]
