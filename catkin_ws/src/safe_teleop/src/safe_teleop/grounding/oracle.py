"""The ``oracle`` grounding backend: the simulator's own segmentation, not perception.

In the pybullet twin the renderer knows which body every pixel shows. Given that segmentation
image (H, W) int (body ids, -1 or any id not in the object table for background) and the table
of objects (id, name, description), the oracle grounds a phrase to the visible object whose name
or description matches it best (``phrases.match_score``). Everything it produces is labelled
``backend = "oracle"`` so no report mistakes it for a perception result.
"""

from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.grounding import phrases as phrase_utils
from safe_teleop.grounding.types import Detection2D

NAME = "oracle"


@dataclass(frozen=True)
class OracleObject:
    """One object of the simulated scene: segmentation id, canonical name, description."""

    id: int
    name: str
    description: str = ""


def objects_from_config(entries: Any) -> List[OracleObject]:
    """Parse the object table: a list of ``{id, name[, description]}`` dicts, or a mapping
    ``{id: name}`` / ``{id: {name, description}}`` (ids may be strings of ints, as in JSON)."""
    if isinstance(entries, Mapping):
        items: List[Dict[str, Any]] = []
        for key, value in entries.items():
            if isinstance(value, Mapping):
                d = dict(value)
                d.setdefault("id", key)
            else:
                d = {"id": key, "name": value}
            items.append(d)
    elif isinstance(entries, (list, tuple)):
        items = list(entries)
    else:
        raise BadInput("oracle objects must be a list of {id, name, description} or a mapping "
                       "id -> name, got %s" % type(entries).__name__)
    out = []  # type: List[OracleObject]
    for item in items:
        if not isinstance(item, Mapping) or "id" not in item or "name" not in item:
            raise BadInput("oracle object %r needs an id and a name" % (item,))
        try:
            body_id = int(item["id"])
        except (TypeError, ValueError):
            raise BadInput("oracle object id %r is not an integer" % (item["id"],)) from None
        name = str(item["name"]).strip()
        if not name:
            raise BadInput("oracle object %d has an empty name" % body_id)
        out.append(OracleObject(body_id, name, str(item.get("description") or "")))
    ids = [o.id for o in out]
    if len(set(ids)) != len(ids):
        raise BadInput("oracle object ids must be unique, got %s" % ids)
    return out


def _box_of(mask: np.ndarray) -> tuple:
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    return (float(cols[0]), float(rows[0]), float(cols[-1] + 1), float(rows[-1] + 1))


class OracleBackend:
    """Ground phrases with the simulator's segmentation image (see module docstring).

    min_pixels: an object showing fewer pixels than this is treated as not visible.
    """

    name = NAME

    def __init__(self, objects: Optional[Iterable[OracleObject]] = None, min_pixels: int = 20):
        self.objects = list(objects or [])
        self.min_pixels = int(min_pixels)

    def warm_up(self) -> None:
        """Nothing to load."""

    def detect(self, rgb: np.ndarray, phrases: Sequence[str],
               segmentation: Optional[np.ndarray] = None,
               objects: Optional[Iterable[OracleObject]] = None) -> List[Detection2D]:
        """Best visible matching object per phrase (phrases without one are left out)."""
        if segmentation is None:
            raise BadInput("the oracle backend needs the simulator's segmentation image "
                           "(H, W) of body ids")
        seg = np.asarray(segmentation)
        if seg.ndim == 3 and seg.shape[2] == 1:
            seg = seg[:, :, 0]
        if seg.shape != rgb.shape[:2]:
            raise BadInput("segmentation is %s but the image is %s" % (seg.shape, rgb.shape[:2]))
        if not np.issubdtype(seg.dtype, np.integer):
            raise BadInput("segmentation must hold integer body ids, got dtype %s" % seg.dtype)
        table = list(objects) if objects is not None else self.objects
        if not table:
            raise BadInput("the oracle backend has no object table (id -> name, description)")
        # pybullet packs the link index in the high bits unless asked not to; keep the body id.
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        ids, counts = np.unique(body, return_counts=True)
        visible = {int(i): int(c) for i, c in zip(ids, counts) if c >= self.min_pixels}
        out = []  # type: List[Detection2D]
        for phrase in phrases:
            best = None  # type: Optional[tuple]
            for obj in table:
                if obj.id not in visible:
                    continue
                score = phrase_utils.match_score(phrase, obj.name, obj.description)
                if score <= 0.0:
                    continue
                key = (score, visible[obj.id])
                if best is None or key > best[0]:
                    best = (key, obj)
            if best is None:
                continue
            obj = best[1]
            mask = body == obj.id
            out.append(Detection2D(phrase=phrase, score=float(best[0][0]), box=_box_of(mask),
                                   mask=mask, label="oracle:%s" % obj.name))
        return out
