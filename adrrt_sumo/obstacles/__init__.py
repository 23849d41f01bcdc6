"""Obstacle sources: synthetic 2D worlds (this package) and, in the closed loop, live SUMO traffic."""
