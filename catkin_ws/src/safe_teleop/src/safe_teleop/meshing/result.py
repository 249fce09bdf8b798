"""``MeshResult``: the conservative convex obstacle that ``mesh_object`` returns."""

import dataclasses
from typing import Any, Dict, Optional

import numpy as np


@dataclasses.dataclass
class MeshResult:
    """A closed convex triangle mesh in the world frame.

    vertices_world: (V, 3) float64, metres, world frame.
    triangles: (T, 3) int32 indices into vertices_world, counter-clockwise seen from outside
        (outward normals).
    stats: what happened: ``pipeline``, ``seconds`` (total), ``stages`` (seconds per stage, in
        order), ``counts`` (points/voxels after each stage), ``fallback`` (bool) and
        ``fallback_reason`` (str, "" when no fallback was needed), ``volume_m3``.
    view: the pipeline "complete" only: the ``fusion.ViewHulls`` of this view (its visible
        hull, its completion, its camera), what multi-view fusion combines; else None.
    """

    vertices_world: np.ndarray
    triangles: np.ndarray
    stats: Dict[str, Any] = dataclasses.field(default_factory=dict)
    view: Optional[Any] = None

    @property
    def fallback(self) -> bool:
        """True when the obstacle is the inflated oriented box (degenerate input)."""
        return bool(self.stats.get("fallback", False))

    @property
    def volume_m3(self) -> float:
        """Enclosed volume (m^3) by the divergence theorem (outward triangles)."""
        return mesh_volume(self.vertices_world, self.triangles)


def mesh_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    """Signed volume (m^3) of a closed triangle mesh with outward (CCW) triangles."""
    if len(triangles) == 0:
        return 0.0
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)
