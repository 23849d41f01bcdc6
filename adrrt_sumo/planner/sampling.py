"""Sampling regions, each drawing a batch of points with a numpy Generator (metres)."""

from __future__ import annotations

import math

import numpy as np

from adrrt_sumo.planner.kernels.guide import ellipse_points

__all__ = ["sample_box", "sample_informed", "informed_into", "sample_near_path"]


def sample_box(rng: np.random.Generator, k: int, bounds) -> np.ndarray:
    """Uniform in the axis-aligned box ``(xmin, ymin, xmax, ymax)``."""
    xmin, ymin, xmax, ymax = bounds
    return rng.uniform((xmin, ymin), (xmax, ymax), size=(k, 2))


def sample_informed(rng: np.random.Generator, k: int, start, goal, c_best: float) -> np.ndarray:
    """Uniform in the ellipse of points whose start + goal distance is below ``c_best`` (the set that can
    still hold a cheaper path, Gammell et al.'s informed set in 2D)."""
    out = np.empty((k, 2))
    informed_into(out, 0, rng, start, goal, c_best)
    return out


def informed_into(out: np.ndarray, row0: int, rng: np.random.Generator, start, goal, c_best: float) -> None:
    """``sample_informed`` into ``out[row0:]`` (in place, one compiled call)."""
    sx, sy = float(start[0]), float(start[1])
    gx, gy = float(goal[0]), float(goal[1])
    c_min = math.hypot(gx - sx, gy - sy)
    c_best = max(c_best, c_min * (1 + 1e-9))
    b = math.sqrt(max(c_best**2 - c_min**2, 0.0)) / 2.0
    ellipse_points(out, row0, rng.random(2 * (len(out) - row0)), (sx + gx) / 2, (sy + gy) / 2,
                   math.atan2(gy - sy, gx - sx), c_best / 2.0, b)


def sample_near_path(rng: np.random.Generator, k: int, path: np.ndarray, sigma_m: float) -> np.ndarray:
    """Points along a polyline (uniform by arc length) with isotropic Gaussian noise ``sigma_m``."""
    seg = np.diff(path, axis=0)
    lengths = np.hypot(seg[:, 0], seg[:, 1])
    if len(lengths) == 0 or lengths.sum() <= 0:
        return np.repeat(path[:1], k, axis=0) + rng.normal(0, sigma_m, (k, 2))
    cum = np.concatenate([[0.0], np.cumsum(lengths)])
    s = rng.random(k) * cum[-1]
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    t = (s - cum[i]) / np.where(lengths[i] > 0, lengths[i], 1.0)
    pts = path[i] + seg[i] * t[:, None]
    return pts + rng.normal(0, sigma_m, (k, 2))
