"""From a planned polyline to what the ego drives: the one path type (``LanePath``, lane coordinates),
smoothing, stitching onto the path being driven, the path follower and the longitudinal controller."""
