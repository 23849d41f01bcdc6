"""Maneuvers: what to aim for on the route (the lane it needs, or a pass around a slow or stopped
leader) and the local planning problem that gets the ego there."""
