"""A driver's decisions, each behind a small seam over plain inputs: whom to yield to (``right_of_way``)
and when to replan (``replan``). Nothing here talks to SUMO."""
