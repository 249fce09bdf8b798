"""The obstacle set the mesher holds: object id -> its current hull (thread-safe).

Bad input never touches it: an entry is only replaced by a new valid MeshResult, and only
removed on an explicit disable. ``entries_to_plain`` / ``meshes_from_plain`` turn the set into
plain lists and back, so the node can keep it on the parameter server across its own restarts.
"""

import threading
import time
from typing import Any, Dict, List, NamedTuple, Optional

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.meshing.result import MeshResult


class Entry(NamedTuple):
    """One held obstacle: its mesh (world frame), when it was made (s, time.time()) and the
    stable integer the rviz markers use."""

    object_id: str
    mesh: MeshResult
    stamp_s: float
    marker_id: int


class Registry:
    """id -> Entry, safe to use from subscriber callbacks, timers and a worker thread."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._entries: Dict[str, Entry] = {}
        self._marker_ids: Dict[str, int] = {}

    def put(self, object_id: str, mesh: MeshResult, stamp_s: Optional[float] = None) -> Entry:
        """Add or replace ``object_id``; returns the stored entry."""
        if not object_id:
            raise ValueError("object id must be a non-empty string")
        with self._lock:
            marker_id = self._marker_ids.setdefault(object_id, len(self._marker_ids))
            entry = Entry(object_id, mesh, time.time() if stamp_s is None else stamp_s,
                          marker_id)
            self._entries[object_id] = entry
            return entry

    def remove(self, object_id: str) -> Optional[Entry]:
        """Forget ``object_id``; returns the removed entry or None if it was not held."""
        with self._lock:
            return self._entries.pop(object_id, None)

    def get(self, object_id: str) -> Optional[Entry]:
        with self._lock:
            return self._entries.get(object_id)

    def snapshot(self) -> List[Entry]:
        """All held entries, sorted by id (a copy: safe to iterate while others write)."""
        with self._lock:
            return [self._entries[k] for k in sorted(self._entries)]

    def ids(self) -> List[str]:
        with self._lock:
            return sorted(self._entries)

    def __len__(self) -> int:
        with self._lock:
            return len(self._entries)


def entries_to_plain(entries: List[Entry]) -> Dict[str, Dict[str, list]]:
    """The held set as plain lists (for the ROS parameter server): id -> vertices, triangles.

    Vertices are in the world frame (m); the stats are not kept.
    """
    return {e.object_id: {"vertices": np.asarray(e.mesh.vertices_world, float).tolist(),
                          "triangles": np.asarray(e.mesh.triangles, int).tolist()}
            for e in entries}


def meshes_from_plain(plain: Any) -> Dict[str, MeshResult]:
    """Inverse of ``entries_to_plain``. Raises BadInput on anything malformed (non-finite
    vertices, indices out of range, not a mapping), so a corrupt saved set is never used."""
    if not isinstance(plain, dict):
        raise BadInput("saved obstacle set must be a mapping id -> {vertices, triangles}")
    out = {}
    for object_id, data in plain.items():
        try:
            V = np.asarray(data["vertices"], dtype=float).reshape(-1, 3)
            T = np.asarray(data["triangles"], dtype=np.int64).reshape(-1, 3)
        except (KeyError, TypeError, ValueError) as exc:
            raise BadInput("saved obstacle %r is malformed: %s" % (object_id, exc)) from None
        if not str(object_id) or len(V) < 4 or len(T) < 4 or not np.all(np.isfinite(V)) \
                or T.min() < 0 or T.max() >= len(V):
            raise BadInput("saved obstacle %r is not a valid closed mesh" % object_id)
        out[str(object_id)] = MeshResult(vertices_world=V, triangles=T.astype(np.int32),
                                         stats={"source": "saved obstacle set"})
    return out
