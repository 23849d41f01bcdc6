"""Sampling regions, each drawing a batch of points with a numpy Generator (metres)."""

from __future__ import annotations

import math

import numpy as np

from adrrt_sumo.planner.kernels.guide import ellipse_points, polyline_points

__all__ = ["sample_box", "sample_informed", "informed_into", "near_path_into"]


def sample_box(rng: np.random.Generator, k: int, bounds) -> np.ndarray:
    """Uniform in the axis-aligned box ``(xmin, ymin, xmax, ymax)``: the numbers of
    ``rng.uniform((xmin, ymin), (xmax, ymax), size=(k, 2))`` (which computes low + (high - low) u from
    the same uniforms u, in the same order), without its ~45 us a call of broadcasting the bounds."""
    xmin, ymin, xmax, ymax = bounds
    u = rng.random((k, 2))
    u *= (float(xmax) - float(xmin), float(ymax) - float(ymin))
    u += (float(xmin), float(ymin))
    return u


def sample_informed(rng: np.random.Generator, k: int, start, goal, c_best: float) -> np.ndarray:
    """Uniform in the ellipse of points whose start + goal distance is below ``c_best`` (the set that can
    still hold a cheaper path, Gammell et al.'s informed set in 2D)."""
    out = np.empty((k, 2))
    informed_into(out, 0, rng, start, goal, c_best)
    return out


def informed_into(out: np.ndarray, row0: int, rng: np.random.Generator, start, goal, c_best: float,
                  ellipse=ellipse_points) -> None:
    """``sample_informed`` into ``out[row0:]`` (in place, one compiled call: ``ellipse``, the kernel
    ``ellipse_points`` or a ``BoundKernel`` of it)."""
    sx, sy = float(start[0]), float(start[1])
    gx, gy = float(goal[0]), float(goal[1])
    c_min = math.hypot(gx - sx, gy - sy)
    c_best = max(c_best, c_min * (1 + 1e-9))
    b = math.sqrt(max(c_best**2 - c_min**2, 0.0)) / 2.0
    ellipse(out, row0, rng.random(2 * (len(out) - row0)), (sx + gx) / 2, (sy + gy) / 2,
                   math.atan2(gy - sy, gx - sx), c_best / 2.0, b)


def near_path_into(out: np.ndarray, k: int, rng: np.random.Generator, path: np.ndarray, cum: np.ndarray,
                   sigma_m: float, along=polyline_points) -> None:
    """``out[:k]``: points along ``path`` (cumulative lengths ``cum``; uniform by arc length) with
    isotropic Gaussian noise ``sigma_m`` (in place, one compiled call: ``along``, the kernel
    ``polyline_points`` or a ``BoundKernel`` of it)."""
    along(out, 0, path, cum, rng.random(k) * cum[-1])
    out[:k] += rng.normal(0.0, sigma_m, (k, 2))
