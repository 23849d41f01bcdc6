"""Compiled (numba) inner loops, by concern: ``collision`` (point and segment tests), ``tree`` (the
RRT* core), ``guide`` (AD-RRT*'s guide search and samples). Python builds their arrays; they only read
the collision data and update the tree in place. ``search`` is the batch loop that runs them;
``freshness`` keeps numba's cache from serving code compiled from older sources."""
