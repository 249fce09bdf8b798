"""The ``pixels`` grounding backend: no learned weights, any registered RGB-D frame.

Per command (one frame, all its phrases): the support plane (``plane``), the objects on it
(``segments``), a description of each (``describe``), then each phrase is matched against all
descriptions (``match``). A phrase that fits nothing, or fits two segments alike, is not
grounded: it goes to ``not_found`` and the reason to the result's notes (the node puts them on
its status topic and its log), so no obstacle is ever made of a guessed object.

Intent (``detect(..., intent=)``): ``"identify"`` (the default; also what a DISABLE needs)
answers one segment or none. ``"enable"`` (an avoid command: the phrase's object becomes an
obstacle) answers the same where the phrase is grounded; where it is not grounded only because
several segments may be the object (``Decision.candidates``), it grounds every candidate, one
detection each (``Detection2D.candidate`` 1, 2, ...), since leaving the named object out is a
collision downstream while an extra obstacle only holds the arm back. A note says so.
"""

import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.grounding.pixels.colors import rgb_to_lab_fast
from safe_teleop.grounding.pixels.describe import Description, describe
from safe_teleop.grounding.pixels.match import MatchParams, decide
from safe_teleop.grounding.pixels.plane import Plane, fit_plane
from safe_teleop.grounding.pixels.segments import Segment, SegmentParams, segment_objects
from safe_teleop.grounding.projection import valid_mask
from safe_teleop.grounding.types import Detection2D

NAME = "pixels"
INTENTS = ("identify", "enable")
BEYOND_PLANE_M = 0.15   # a segment centred this far beyond the plane's far edge is not on it, m


@dataclass
class SceneView:
    """What the backend saw in one frame (camera frame; see ``describe`` for the view frame)."""

    plane: Optional[Plane]
    valid: Optional[np.ndarray] = None   # (H, W) bool: finite points in front of the camera
    segments: List[Segment] = field(default_factory=list)
    descriptions: List[Description] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)
    timings: Dict[str, float] = field(default_factory=dict)        # wall time per stage, s
    timings_cpu: Dict[str, float] = field(default_factory=dict)    # process CPU time, s


def _box_of(mask: np.ndarray) -> Tuple[float, float, float, float]:
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    return (float(cols[0]), float(rows[0]), float(cols[-1] + 1), float(rows[-1] + 1))


def _back_edge(cloud: np.ndarray, valid: np.ndarray, plane: Plane, stride: int = 4) -> float:
    """How far the support plane reaches away from the camera (m, the view frame's away axis):
    the 99.5th percentile over its points (subsampled every ``stride`` px)."""
    pts = cloud[::stride, ::stride][valid[::stride, ::stride]].astype(np.float64)
    on = pts[np.abs(plane.height(pts)) < 0.01]
    if not len(on):
        return float("inf")
    away = (on + plane.d * plane.normal) @ plane.basis()[1]
    return float(np.quantile(away, 0.995))


class PixelsBackend:
    """Segment the support plane's objects, describe them, match phrases (module docstring).

    known: the known objects ({name, description[, shape, color]}): a phrase naming one is read
    as its description and declared shape / colour.
    """

    name = NAME

    def __init__(self, segment_params: Optional[SegmentParams] = None,
                 match_params: Optional[MatchParams] = None,
                 known: Optional[Sequence[Dict[str, Any]]] = None) -> None:
        self.segment_params = segment_params or SegmentParams()
        self.match_params = match_params or MatchParams()
        self.known = list(known or [])
        self.last_view: Optional[SceneView] = None

    def warm_up(self) -> None:
        """Build the colour table and run once on a synthetic frame (a box on a plane)."""
        rgb_to_lab_fast(np.zeros((1, 3), dtype=np.uint8))
        h, w = 96, 128
        v, u = np.mgrid[0:h, 0:w].astype(np.float32)
        z = np.full((h, w), 1.0, dtype=np.float32)
        z[32:64, 48:80] = 0.95
        cloud = np.stack([(u - w / 2) * z / 120.0, (v - h / 2) * z / 120.0, z], axis=-1)
        rgb = np.full((h, w, 3), 120, dtype=np.uint8)
        rgb[32:64, 48:80] = (200, 30, 30)
        self.view(rgb, cloud)

    def view(self, rgb: np.ndarray, cloud: np.ndarray) -> SceneView:
        """Plane, segments and descriptions of one frame."""
        t0, c0 = time.perf_counter(), time.process_time()
        valid = valid_mask(cloud)
        plane = fit_plane(cloud, valid)
        t1, c1 = time.perf_counter(), time.process_time()
        out = SceneView(plane=plane, valid=valid)
        if plane is None:
            out.notes.append("no support plane (table top) found in the cloud")
            return out
        out.segments, out.notes = segment_objects(rgb, cloud, valid, plane, self.segment_params)
        t2, c2 = time.perf_counter(), time.process_time()
        descriptions = [describe(s, cloud, plane) for s in out.segments]
        back = _back_edge(cloud, valid, plane)
        keep = []
        for seg, desc in zip(out.segments, descriptions):
            if desc.is_panel(plane.d, back):
                out.notes.append("left out a vertical face without a top (%d px, %s): a "
                                 "panel, not an object" % (desc.pixels, desc.summary()))
            elif desc.centre[1] > back + BEYOND_PLANE_M:
                out.notes.append("left out a segment beyond the support plane's far edge "
                                 "(%d px, %s; the edge %.2f m away)"
                                 % (desc.pixels, desc.summary(), back))
            else:
                keep.append((seg, desc))
        for k, (seg, desc) in enumerate(keep):
            seg.index = desc.index = k
        out.segments = [s for s, _ in keep]
        out.descriptions = [d for _, d in keep]
        t3, c3 = time.perf_counter(), time.process_time()
        out.timings = {"plane": t1 - t0, "segments": t2 - t1, "describe": t3 - t2}
        out.timings_cpu = {"plane": c1 - c0, "segments": c2 - c1, "describe": c3 - c2}
        return out

    def detect(self, rgb: np.ndarray, phrases: Sequence[str], cloud: Optional[np.ndarray] = None,
               objects: Optional[Sequence[Dict[str, Any]]] = None, intent: str = "identify"
               ) -> Tuple[List[Detection2D], List[str]]:
        """The segment each phrase means (phrases without one are left out) and the notes:
        one line per phrase not grounded, saying why. intent: "identify" or "enable" (module
        docstring: an enable grounds every candidate of an ambiguous phrase)."""
        if cloud is None:
            raise BadInput("the pixels backend needs the organized cloud registered to the image")
        if intent not in INTENTS:
            raise BadInput("grounding intent must be one of %s, got %r"
                           % (", ".join(INTENTS), intent))
        known = list(objects) if objects is not None else self.known
        view = self.view(rgb, cloud)
        self.last_view = view
        found: List[Detection2D] = []
        notes: List[str] = []
        t0, c0 = time.perf_counter(), time.process_time()
        for phrase in phrases:
            if view.plane is None:
                notes.append("%r: not grounded: no support plane in view" % phrase)
                continue
            decision = decide(phrase, view.descriptions, self.match_params, known)
            if decision.index is not None:
                picked, rank = [decision.index], 0
            elif intent == "enable" and decision.candidates:
                picked, rank = list(decision.candidates), 1
                notes.append("%r: ambiguous, so every one of its %d candidates is grounded (an "
                             "enable: obstacles only grow): %s"
                             % (phrase, len(picked), decision.reason))
            else:
                notes.append("%r: not grounded: %s" % (phrase, decision.reason))
                continue
            for k, index in enumerate(picked):
                seg = view.segments[index]
                desc = view.descriptions[index]
                mask = seg.mask()
                found.append(Detection2D(
                    phrase=phrase, score=float(min(1.0, decision.score)), box=_box_of(mask),
                    mask=mask, candidate=rank + k if rank else 0,
                    label="pixels:%s %s #%d%s" % (desc.colour, desc.shape, desc.index,
                                                  " candidate %d/%d" % (k + 1, len(picked))
                                                  if rank else "")))
        view.timings["match"] = time.perf_counter() - t0
        view.timings_cpu["match"] = time.process_time() - c0
        return found, notes
