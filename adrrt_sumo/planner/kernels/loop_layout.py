"""The layout of the compiled batch loop's arrays (``kernels.search``): the run's constants ``p`` (floats)
and ``q`` (integers, -1 where a limit is unset), its state ``f`` (floats) and ``i`` (integers), a row of
its region log, and why a call returned. Each field is named twice: in the dicts for Python, as an
integer constant (``P_GX``...) for the kernels."""

from __future__ import annotations

CALL_SAMPLES = 1024  # a call starts no batch once it has drawn this many samples
LIMIT, YIELD, IMPROVED, LOG_FULL = 0, 1, 2, 3  # why a call returned

# P: the run's constants (floats)
P = dict(xmin=0, ymin=1, xmax=2, ymax=3, sx=4, sy=5, gx=6, gy=7, step=8, gamma=9, cap_density=10,
         goal_tol=11, goal_bias=12, guide_bias=13, path_bias=14, sigma=15, near_m=16, advance_fraction=17,
         initial_angle=18, angle_increase=19, max_length=20, c_min=21, guide_length=22, rho=23, chord=24,
         goal_heading=25, goal_radius=26, max_detour=27, k_near=28, jitter=29, informed_axis=30, eta=31)
# Q: the run's constants (integers; -1: no such limit)
Q = dict(region=0, informed=1, radius_doubling=2, goal_in_region=3, max_samples=4, after_first=5,
         max_nodes=6, stall_samples=7, kinematic=8, has_piece=9, prune_every=10, stop_at_first=11)
# F: the state (floats): best cost, AD-RRT*'s apex, its arc length, the tree's front, angle, A_length, and
# the region the samples come from (apex, axis, length, half-angle, band)
F = dict(best_cost=0, apex_x=1, apex_y=2, s_apex=3, s_front=4, angle=5, length=6, r_apex_x=7, r_apex_y=8,
         r_axis=9, r_length=10, r_half=11, r_band=12, c_best=13)
# I: the state (integers)
I = dict(samples_done=0, samples_at_first=1, best_node=2, batch=3, solved=4, stall=5, samples_seen=6,
         widenings=7, lengthenings=8, advances=9, region_id=10, goal_region_id=11, goal_inside=12, n_log=13,
         stop=14, n_path=15, pruned=16)
N_P, N_Q, N_F, N_I = len(P), len(Q), len(F), len(I)
# a row of the region log: samples drawn when it was made, apex x, y, axis, length, half-angle, band,
# the guide's arc lengths s0, s1 it follows, and 1 for the region between the ends (0: along the guide)
LOG_COLS = 10

# the fields as constants numba folds in (P_: p, Q_: q, F_: f, I_: i)
(P_XMIN, P_YMIN, P_XMAX, P_YMAX, P_SX, P_SY, P_GX, P_GY, P_STEP, P_GAMMA, P_CAPD, P_GTOL, P_GBIAS, P_GUIDEB, P_PATHB, P_SIGMA,
 P_NEAR, P_ADVF, P_ANG0, P_ANGINC, P_MAXLEN, P_CMIN, P_GLEN, P_RHO, P_CHORD, P_GH, P_GRAD, P_DETOUR, P_KNEAR, P_JITTER,
 P_IAXIS, P_ETA) = range(N_P)
(Q_REGION, Q_INFORMED, Q_DOUBLING, Q_GINREG, Q_MAXS, Q_AFTER, Q_MAXN, Q_STALLS, Q_KIN, Q_PIECE, Q_PRUNE, Q_STOPFIRST) = range(N_Q)
(F_BEST, F_AX, F_AY, F_SAPEX, F_SFRONT, F_ANGLE, F_LEN, F_RAX, F_RAY, F_RAXIS, F_RLEN, F_RHALF, F_RBAND, F_CBEST) = range(N_F)
(I_DONE, I_ATFIRST, I_BNODE, I_BATCH, I_SOLVED, I_STALL, I_SEEN, I_WIDEN, I_LENGTHEN, I_ADV, I_RID, I_GRID, I_GIN, I_NLOG,
 I_STOP, I_NPATH, I_PRUNED) = range(N_I)
