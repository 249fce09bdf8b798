"""A sparse voxel grid over a point cloud: occupied cells, their points, their neighbours.

Pure numpy. Cells are addressed by integer coordinates ``ijk = floor((p - origin) / size)``
packed into one int64 key; occupied keys are kept sorted so that neighbour look-ups are
``searchsorted`` calls over the occupied cells only (cost independent of the cloud's extent).
"""

import itertools
from typing import Optional

import numpy as np

_DENSE_CELLS = 1 << 20  # grids up to this many cells count occupancy with bincount

#: the 26 neighbour offsets of a cell
OFFSETS_26 = np.array([o for o in itertools.product((-1, 0, 1), repeat=3) if any(o)],
                      dtype=np.int64)


def column_bounds(points: np.ndarray):
    """(min, max) of the columns of a C-contiguous (N, 3) array, fast.

    numpy reduces an (N, 3) array over axis 0 three elements at a time; viewing it as rows
    of 64 points makes the inner loop long.
    """
    points = np.ascontiguousarray(points)
    n = len(points) - len(points) % 64
    parts = [points[n:]] if n < len(points) else []
    if n:
        wide = points[:n].reshape(-1, 192)
        parts += [wide.min(axis=0).reshape(64, 3), wide.max(axis=0).reshape(64, 3)]
    stacked = np.vstack(parts)
    return stacked.min(axis=0), stacked.max(axis=0)


class VoxelGrid:
    """Occupied voxels of ``points`` (any frame, metres) with edge ``size_m``.

    Attributes: ``inverse`` (N,) cell index of every point, ``counts`` (M,) points per cell,
    ``ijk`` (M, 3) integer cell coordinates, ``centers`` (M, 3) cell centres; ``centroids``
    (M, 3), the mean point of every cell, is computed on first use.
    """

    def __init__(self, points: np.ndarray, size_m: float) -> None:
        self.size_m = float(size_m)
        self.origin, top = column_bounds(points)
        # the +1 shift and +3 leave room for the -1/+1 neighbour offsets without wrapping
        # the same expression for the top corner and for every point (floating-point
        # monotonic), so no cell index exceeds dims - 2
        inv = 1.0 / self.size_m
        self.dims = np.floor((top - self.origin) * inv).astype(np.int64) + 3
        if float(self.dims[0]) * float(self.dims[1]) * float(self.dims[2]) > 2.0 ** 62:
            raise ValueError("voxel grid too large: %s cells of %.4f m" % (self.dims, size_m))
        n_cells = int(self.dims[0] * self.dims[1] * self.dims[2])
        if n_cells < 2 ** 52 and points.dtype == np.float64:  # keys exact in float64
            key = self._float_keys(points, inv)
        else:
            ijk = np.floor((points - self.origin) * inv).astype(np.int64)
            ijk += 1
            key = self._pack(ijk)
        self._lut: Optional[np.ndarray] = None
        if n_cells <= _DENSE_CELLS:
            # a bool occupancy and an int32 look-up table (a fifth of the memory of an
            # int64 bincount over every cell: fresh pages cost more than the counting)
            occupied = np.zeros(n_cells, dtype=bool)
            occupied[key] = True
            self.keys = np.flatnonzero(occupied)
            self._lut = np.full(n_cells, -1, dtype=np.int32)
            self._lut[self.keys] = np.arange(len(self.keys), dtype=np.int32)
            self.inverse = self._lut[key].astype(np.int64)
            self.counts = np.bincount(self.inverse, minlength=len(self.keys))
        else:
            self.keys, self.inverse, self.counts = np.unique(
                key, return_inverse=True, return_counts=True)
            self.inverse = self.inverse.reshape(-1)
        self.ijk = self._unpack(self.keys)
        self.centers = self.origin + (self.ijk - 0.5) * self.size_m
        self._points = points
        self._centroids: Optional[np.ndarray] = None
        self._neighbours: Optional[np.ndarray] = None
        self._neighbour_counts: Optional[np.ndarray] = None

    @property
    def centroids(self) -> np.ndarray:
        """(M, 3) mean of the points of every cell."""
        if self._centroids is None:
            m = len(self.keys)
            self._centroids = np.stack(
                [np.bincount(self.inverse, weights=self._points[:, i], minlength=m)
                 for i in range(3)], axis=1) / self.counts[:, None]
        return self._centroids

    def __len__(self) -> int:
        return len(self.keys)

    def _float_keys(self, points: np.ndarray, inv: float) -> np.ndarray:
        """The packed key of every point, ``_pack(floor((p - origin) * inv) + 1)``, one
        column at a time in float64 (every value an integer below 2^52: exact), converted
        once: the same keys without the (N, 3) temporaries."""
        key = None
        for k, factor in enumerate((float(self.dims[1] * self.dims[2]), float(self.dims[2]), 1.0)):
            col = points[:, k] - self.origin[k]
            col *= inv
            np.floor(col, out=col)
            col += 1.0
            if factor != 1.0:
                col *= factor
            if key is None:
                key = col
            else:
                key += col
        return key.astype(np.int64)

    def _pack(self, ijk: np.ndarray) -> np.ndarray:
        return (ijk[:, 0] * self.dims[1] + ijk[:, 1]) * self.dims[2] + ijk[:, 2]

    def _unpack(self, key: np.ndarray) -> np.ndarray:
        k = key // self.dims[2]
        return np.stack([k // self.dims[1], k % self.dims[1], key % self.dims[2]], axis=1)

    def lookup(self, ijk: np.ndarray) -> np.ndarray:
        """Index of the occupied cell at each row of ``ijk`` (M', 3), or -1 where empty."""
        return self._lookup_key(self._pack(ijk))

    def _lookup_key(self, key: np.ndarray) -> np.ndarray:
        if self._lut is not None:
            return self._lut[key]
        pos = np.searchsorted(self.keys, key)
        pos = np.minimum(pos, len(self.keys) - 1)
        return np.where(self.keys[pos] == key, pos, -1)

    def _offset_keys(self) -> np.ndarray:
        """Packed-key difference of each of the 26 neighbour offsets. Every occupied cell
        lies at least one cell inside the grid, so key + offset never wraps."""
        return (OFFSETS_26[:, 0] * self.dims[1] + OFFSETS_26[:, 1]) * self.dims[2] \
            + OFFSETS_26[:, 2]

    def neighbour_pairs(self):
        """(i, j) index arrays of occupied 26-neighbour cell pairs (each pair once per side)."""
        nbr = self.neighbours()
        i = np.repeat(np.arange(len(self)), nbr.shape[1])
        j = nbr.ravel()
        ok = j >= 0
        return i[ok], j[ok]

    def neighbours(self) -> np.ndarray:
        """(M, 26) index of each cell's occupied 26-neighbours, -1 where empty (cached)."""
        if self._neighbours is None:
            keys = self.keys[:, None] + self._offset_keys()[None, :]  # (M, 26)
            self._neighbours = self._lookup_key(keys.ravel()).reshape(keys.shape)
            self._neighbour_counts = (self._neighbours >= 0).sum(axis=1)
        return self._neighbours

    def neighbour_counts(self) -> np.ndarray:
        """(M,) number of occupied cells among the 26 neighbours of each occupied cell."""
        self.neighbours()
        return self._neighbour_counts

    def dilate(self, mask: np.ndarray, steps: int = 1,
               allowed: Optional[np.ndarray] = None) -> np.ndarray:
        """(M,) bool: ``mask`` grown ``steps`` times into occupied 26-neighbour cells
        (only into ``allowed`` cells when given)."""
        nbr = self.neighbours()
        out = mask.copy()
        frontier = mask
        for _ in range(steps):  # grow from the cells added last only
            reached = nbr[frontier].ravel()
            new = np.zeros(len(out), dtype=bool)
            new[reached[reached >= 0]] = True
            new &= ~out
            if allowed is not None:
                new &= allowed
            if not new.any():
                break
            out |= new
            frontier = new
        return out
