"""``MeshResult``: the conservative convex obstacle that ``mesh_object`` returns."""

import dataclasses
import time
from typing import Any, Dict, Optional

import numpy as np


@dataclasses.dataclass
class MeshResult:
    """A closed convex triangle mesh in the world frame.

    vertices_world: (V, 3) float64, metres, world frame.
    triangles: (T, 3) int32 indices into vertices_world, counter-clockwise seen from outside
        (outward normals).
    stats: what happened: ``pipeline``, ``seconds`` (total), ``stages`` (wall seconds per stage, in
        order), ``stages_cpu`` (the same stages' process CPU seconds; fast and complete
        pipelines), ``counts`` (points/voxels after each stage), ``fallback`` (bool) and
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


class StageClock:
    """Seconds per pipeline stage, wall and CPU: ``lap(name)`` stores the time since the
    last lap (or since the clock was made) in ``stats["stages"][name]`` (wall,
    ``time.perf_counter``) and ``stats["stages_cpu"][name]`` (process CPU time of all
    threads, ``time.process_time``). On a loaded machine the wall figure counts the time
    other processes ran; the CPU figure is this process's own work."""

    def __init__(self, stats: Dict[str, Any]) -> None:
        self.wall = stats.setdefault("stages", {})
        self.cpu = stats.setdefault("stages_cpu", {})
        self._wall_t = time.perf_counter()
        self._cpu_t = time.process_time()

    def lap(self, name: str) -> None:
        """Close the stage ``name`` (s) and start the next one."""
        wall, cpu = time.perf_counter(), time.process_time()
        self.wall[name] = wall - self._wall_t
        self.cpu[name] = cpu - self._cpu_t
        self._wall_t, self._cpu_t = wall, cpu
