"""SUMO side of the closed loop, and the only package that calls libsumo: the session, the ego's insertion
and pose write-back, the live traffic view, background traffic, ``adrrt run``, and the loop itself."""
