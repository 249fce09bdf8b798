"""The obstacle set the mesher holds: object id -> its current hull (thread-safe).

Bad input never touches it: an entry is only replaced by a new valid MeshResult, and only
removed on an explicit disable.
"""

import threading
import time
from typing import Dict, List, NamedTuple, Optional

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
