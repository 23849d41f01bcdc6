"""Sampling regions, each drawing a batch of points with a numpy Generator (metres)."""

from __future__ import annotations

import math

import numpy as np


__all__ = ["sample_box", "sample_informed", "sample_near_path"]


def sample_box(rng: np.random.Generator, k: int, bounds) -> np.ndarray:
    """Uniform in the axis-aligned box ``(xmin, ymin, xmax, ymax)``."""
    xmin, ymin, xmax, ymax = bounds
    return rng.uniform((xmin, ymin), (xmax, ymax), size=(k, 2))


def sample_informed(rng: np.random.Generator, k: int, start, goal, c_best: float) -> np.ndarray:
    """Uniform in the ellipse of points whose start + goal distance is below ``c_best`` (the set that can
    still hold a cheaper path, Gammell et al.'s informed set in 2D)."""
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    c_min = float(np.linalg.norm(goal - start))
    c_best = max(c_best, c_min * (1 + 1e-9))
    a = c_best / 2.0
    b = math.sqrt(max(c_best**2 - c_min**2, 0.0)) / 2.0
    theta = math.atan2(goal[1] - start[1], goal[0] - start[0])
    r = np.sqrt(rng.random(k))
    phi = rng.random(k) * 2 * math.pi
    ex, ey = a * r * np.cos(phi), b * r * np.sin(phi)
    c, s = math.cos(theta), math.sin(theta)
    centre = (start + goal) / 2
    return np.column_stack([centre[0] + c * ex - s * ey, centre[1] + s * ex + c * ey])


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
