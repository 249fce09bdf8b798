"""Result types of the grounding stage (no ROS, no torch).

A *detection* is one phrase grounded in one camera frame: a 2-D box and mask in the image and
the 3-D points of the registered organized cloud under the mask, in the camera optical frame
(x right, y down, z forward; metres).
"""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

CANDIDATE_SEP = "#"   # the obstacle of a phrase's k-th candidate (k >= 2) is "<phrase>#<k>"


def obstacle_key(phrase: str, candidate: int = 0) -> str:
    """The obstacle id of a detection: the phrase for the answer (candidate 0) and for the
    first candidate of an ambiguous enable, ``"<phrase>#<k>"`` for its k-th (k >= 2)."""
    return phrase if candidate <= 1 else "%s%s%d" % (phrase, CANDIDATE_SEP, candidate)


def keys_of(name: str, keys: Any) -> List[str]:
    """The obstacle ids among ``keys`` made for ``name``: ``name`` itself and its further
    candidates ``name#k`` (what removing ``name`` removes)."""
    out = []
    for key in keys:
        if key == name:
            out.append(key)
        elif key.startswith(name + CANDIDATE_SEP) and key[len(name) + 1:].isdigit():
            out.append(key)
    return out


@dataclass
class Detection2D:
    """What a detector backend returns for one phrase, before the mask selects 3-D points.

    box: (x0, y0, x1, y1) in pixels, continuous image coordinates (pixel column u covers
    [u, u + 1)), so a box around columns 3..5 and rows 2..4 is (3, 2, 6, 5).
    mask: (H, W) bool, True on the object's pixels.
    score: confidence in [0, 1].
    label: what the backend itself calls the detection (Grounding DINO's decoded text label,
    the oracle's object name), for logs.
    candidate: 0 for the answer; k >= 1 for the k-th of the candidates an ambiguous phrase of an
    enable grounds (the pixels backend, ``intent="enable"``; ``obstacle_key``).
    """

    phrase: str
    score: float
    box: Tuple[float, float, float, float]
    mask: np.ndarray
    label: str = ""
    candidate: int = 0


@dataclass
class Detection:
    """One grounded phrase: the 2-D detection plus its points (N, 3) float32, camera frame, m."""

    phrase: str
    score: float
    box: Tuple[float, float, float, float]
    mask: np.ndarray
    points: np.ndarray
    label: str = ""
    candidate: int = 0     # as Detection2D.candidate

    @property
    def key(self) -> str:
        """Its obstacle id (``obstacle_key``)."""
        return obstacle_key(self.phrase, self.candidate)

    def as_dict(self, with_points: bool = True, with_mask: bool = False) -> Dict[str, Any]:
        """JSON-friendly view (points as lists of [x, y, z] in metres, camera frame)."""
        out = {
            "phrase": self.phrase,
            "score": float(self.score),
            "box": [float(v) for v in self.box],
            "label": self.label,
            "candidate": int(self.candidate),
            "mask_pixels": int(self.mask.sum()),
            "point_count": int(self.points.shape[0]),
        }  # type: Dict[str, Any]
        if with_points:
            out["points"] = self.points.astype(float).round(5).tolist()
        if with_mask:
            out["mask"] = self.mask.astype(np.uint8).tolist()
        return out


@dataclass
class GroundingResult:
    """All phrases of one command, grounded in one frame.

    detections: the best detection per phrase that was found (in the order of the phrases);
    for an ambiguous phrase of an enable (pixels, ``intent="enable"``) every candidate, each
    with its ``candidate`` number and obstacle id ``key``.
    not_found: phrases with no detection above the thresholds, or whose mask had no valid point.
    backend: "oracle" or "transformers" (so no one mistakes the oracle for perception).
    seconds: wall time of the whole call (detection + masks + projection), s.
    timings: seconds per step (e.g. detect, masks, project).
    """

    detections: List[Detection] = field(default_factory=list)
    not_found: List[str] = field(default_factory=list)
    backend: str = ""
    seconds: float = 0.0
    timings: Dict[str, float] = field(default_factory=dict)
    notes: List[str] = field(default_factory=list)

    def by_phrase(self, phrase: str) -> Optional[Detection]:
        """The detection of ``phrase`` (as given to ``ground``), or None."""
        for det in self.detections:
            if det.phrase == phrase:
                return det
        return None

    def as_dict(self, with_points: bool = True) -> Dict[str, Any]:
        return {
            "backend": self.backend,
            "detections": [d.as_dict(with_points=with_points) for d in self.detections],
            "not_found": list(self.not_found),
            "seconds": self.seconds,
            "timings": dict(self.timings),
            "notes": list(self.notes),
        }
