"""Row-wise vector helpers for (N, 3) arrays, the same arithmetic as numpy's general ones
(``np.cross``, ``np.linalg.norm(axis=1)``: bit for bit) without their per-call overhead."""

import numpy as np


def cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.cross(a, b)`` of (N, 3) arrays (same component formulas and order)."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=1)


def norm_rows(x: np.ndarray) -> np.ndarray:
    """``np.linalg.norm(x, axis=1)`` of an (N, 3) array (the sum in the same order)."""
    return np.sqrt(x[:, 0] * x[:, 0] + x[:, 1] * x[:, 1] + x[:, 2] * x[:, 2])
