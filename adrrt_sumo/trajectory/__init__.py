"""From a planned polyline to what the ego drives: a smooth path with arc length and a speed profile."""
