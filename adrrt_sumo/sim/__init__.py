"""SUMO side of the closed loop: the libsumo session, background traffic, the ego's write-back."""
