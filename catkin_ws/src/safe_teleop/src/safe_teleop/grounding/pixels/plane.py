"""The support plane (table top) of an organized cloud, by RANSAC.

Camera optical frame (x right, y down, z forward; metres). The plane is ``n . p + d = 0`` with
the unit normal ``n`` pointing to the camera's side, so ``height(p) = n . p + d`` is the height
of a point above the plane (m, positive above). RANSAC draws 3-point planes from a regular
subsample of the valid points, keeps the one with the most points within ``inlier_m``, and
refines it by least squares on its inliers. Seeded, so a frame always gives the same plane.
"""

from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.grounding.pixels.vec import cross_rows, norm_rows


@dataclass
class Plane:
    """``n . p + d = 0``, n (3,) unit, towards the camera (camera frame, m)."""

    normal: np.ndarray
    d: float
    inlier_fraction: float  # of the subsampled valid points, within inlier_m
    _basis: Optional[np.ndarray] = field(default=None, init=False, repr=False, compare=False)

    def height(self, points: np.ndarray) -> np.ndarray:
        """Signed height above the plane (m) of points (..., 3)."""
        return points @ self.normal + self.d

    def basis(self) -> np.ndarray:
        """Rows: left, away, up (unit, camera frame). ``left`` is the camera's -x and ``away``
        its +z, both projected onto the plane: the view frame on the table (for a head looking
        straight ahead, the robot's left and forward). Computed once (read only)."""
        if self._basis is not None and np.array_equal(self._basis[2], self.normal):
            return self._basis
        up = self.normal
        away = np.array([0.0, 0.0, 1.0]) - up * up[2]
        if np.linalg.norm(away) < 1e-6:        # camera looking straight down
            away = np.array([0.0, -1.0, 0.0]) - up * (-up[1])
        away /= np.linalg.norm(away)
        left = np.cross(up, away)
        self._basis = np.stack([left, away, up])
        self._basis.flags.writeable = False
        return self._basis


def _ransac(sub: np.ndarray, rng: np.random.Generator, inlier_m: float,
            iterations: int) -> Optional[Tuple[np.ndarray, float]]:
    """Best plane (n, d) of points (N, 3) by RANSAC + least-squares refinement, or None."""
    if sub.shape[0] < 3:
        return None
    test = sub if sub.shape[0] <= 2000 else sub[rng.choice(sub.shape[0], 2000, replace=False)]
    tri = rng.integers(0, sub.shape[0], size=(iterations, 3))
    a, b, c = sub[tri[:, 0]], sub[tri[:, 1]], sub[tri[:, 2]]
    normals = cross_rows(b - a, c - a)
    norms = norm_rows(normals)
    ok = norms > 1e-9
    normals, a = normals[ok] / norms[ok, None], a[ok]
    if not len(normals):
        return None
    ds = -np.einsum("ij,ij->i", normals, a)
    counts = (np.abs(test @ normals.T + ds[None, :]) < inlier_m).sum(axis=0)
    k = int(np.argmax(counts))
    n, d = normals[k], float(ds[k])
    for _ in range(2):   # refine: least squares on the inliers
        inl = sub[np.abs(sub @ n + d) < inlier_m]
        if inl.shape[0] < 3:
            break
        centre = inl.mean(axis=0)
        _, _, vt = np.linalg.svd(inl - centre, full_matrices=False)
        n = vt[2]
        d = -float(n @ centre)
    if d < 0:   # the camera (origin) must be above: height(0) = d > 0
        n, d = -n, -d
    return n, d


def fit_plane(cloud: np.ndarray, valid: np.ndarray, inlier_m: float = 0.01,
              iterations: int = 60, stride: int = 6, seed: int = 0,
              min_inliers: int = 200, candidates: int = 3,
              stuff_range_m: Tuple[float, float] = (0.015, 0.35)) -> Optional[Plane]:
    """The support plane of an organized cloud (H, W, 3), or None when there is none.

    Up to ``candidates`` planes are found one after the other (each on the points the previous
    ones left); of those parallel to the largest, the support is the one with the most points
    standing ``stuff_range_m`` above it (objects), so a shelf board seen from above or the
    floor does not win over the table the objects stand on. valid: (H, W) bool, finite points.
    stride: subsample step in pixels for the search.
    """
    sub = cloud[::stride, ::stride][valid[::stride, ::stride]].astype(np.float64)
    if sub.shape[0] < max(3, min_inliers):
        return None
    rng = np.random.default_rng(seed)
    planes = []  # type: List[Tuple[np.ndarray, float, int]]
    rest = sub
    for _ in range(max(1, candidates)):
        found = _ransac(rest, rng, inlier_m, iterations)
        if found is None:
            break
        n, d = found
        on = np.abs(rest @ n + d) < inlier_m
        count = int(np.count_nonzero(np.abs(sub @ n + d) < inlier_m))
        if count < min_inliers:
            break
        planes.append((n, d, count))
        rest = rest[~on]
        if rest.shape[0] < min_inliers:
            break
    if not planes:
        return None
    n0 = planes[0][0]
    on_any = np.zeros(sub.shape[0], dtype=bool)
    for n, d, _ in planes:
        on_any |= np.abs(sub @ n + d) < inlier_m
    best, best_stuff = planes[0], -1
    for plane in planes:
        n, d, _ = plane
        if abs(float(n @ n0)) < 0.97:
            continue
        h = sub @ n + d
        stuff = int(np.count_nonzero((h > stuff_range_m[0]) & (h < stuff_range_m[1]) & ~on_any))
        if stuff > best_stuff + 20:
            best, best_stuff = plane, stuff
    n, d, count = best
    return Plane(normal=n.astype(np.float64), d=float(d),
                 inlier_fraction=count / float(sub.shape[0]))


def require_plane(plane: Optional[Plane]) -> Plane:
    """The plane, or BadInput saying that no support surface was seen."""
    if plane is None:
        raise BadInput("no support plane (table top) found in the cloud")
    return plane
