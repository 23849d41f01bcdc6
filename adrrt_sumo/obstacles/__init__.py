"""What the ego perceives: the frozen ``ObstacleSet`` every obstacle source hands over (live SUMO traffic in
``adrrt_sumo.sim.traffic_view``, scripted traffic here), the drivable area, and synthetic 2D worlds."""
