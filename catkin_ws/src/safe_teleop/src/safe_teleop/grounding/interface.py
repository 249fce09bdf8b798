"""The one interface of the grounding stage: ``ground(rgb, cloud_camera, phrases, ...)``.

    from safe_teleop.grounding import ground, make_backend, GroundingParams
    backend = make_backend(GroundingParams(backend="transformers"))     # loads + warms up once
    result = ground(rgb, cloud_camera, ["red box", "mug"], backend)
    result.detections[0].points      # (N, 3) float32, camera optical frame, m
    result.not_found                 # phrases not grounded

rgb: (H, W, 3) uint8. cloud_camera: (H, W, 3) float, organized and registered to the image
(``cloud[v, u]`` is pixel (u, v)'s point, camera optical frame, m, NaN invalid). The oracle
backend also needs ``segmentation`` (H, W) int body ids and the object table; for the pixels
backend ``objects`` is the known-objects table ({name, description[, shape, color]}), which
lets a phrase name a known object.
"""

import time
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.grounding import phrases as phrase_utils
from safe_teleop.grounding.oracle import OracleBackend, OracleObject, objects_from_config
from safe_teleop.grounding.params import GroundingParams
from safe_teleop.grounding.projection import check_organized_cloud, points_from_mask, valid_mask
from safe_teleop.grounding.types import Detection, GroundingResult


def make_backend(params: GroundingParams, objects: Optional[Iterable[Any]] = None) -> Any:
    """The backend ``params.backend`` names, loaded (and warmed up when ``params.warm_up``).

    objects: the oracle's object table (``OracleObject`` or dicts {id, name, description});
    for ``pixels`` the known objects ({name, description[, shape, color]}).
    Raises BadInput (``WeightsMissing`` for absent model weights, with how to get them).
    """
    if params.backend == "pixels":
        from safe_teleop.grounding.pixels import PixelsBackend
        from safe_teleop.grounding.pixels.match import MatchParams

        backend = PixelsBackend(match_params=MatchParams(min_score=params.pixels_min_score,
                                                         max_ratio=params.pixels_max_ratio),
                                known=known_objects(objects))
        if params.warm_up:
            backend.warm_up()
        return backend
    if params.backend == "oracle":
        table = None
        if objects is not None:
            table = [o if isinstance(o, OracleObject) else None for o in objects]
            if any(o is None for o in table):
                table = objects_from_config(list(objects))
        return OracleBackend(table, min_pixels=params.oracle_min_pixels)
    from safe_teleop.grounding.transformers_backend import TransformersBackend

    backend = TransformersBackend(params)
    backend.load()
    return backend


def known_objects(objects: Optional[Iterable[Any]]) -> List[Dict[str, Any]]:
    """The known-objects table as dicts {name, description[, shape, color]} (entries without a
    name are dropped; ``OracleObject`` entries give their name and description)."""
    out: List[Dict[str, Any]] = []
    for o in objects or []:
        if isinstance(o, OracleObject):
            out.append({"name": o.name, "description": o.description})
        elif isinstance(o, dict) and o.get("name"):
            out.append(dict(o))
    return out


def check_image(rgb: Any) -> np.ndarray:
    """(H, W, 3) uint8 or raise BadInput."""
    img = np.asarray(rgb)
    if img.ndim != 3 or img.shape[2] != 3 or img.shape[0] == 0 or img.shape[1] == 0:
        raise BadInput("RGB image must be (H, W, 3), got shape %s" % (img.shape,))
    if img.dtype != np.uint8:
        raise BadInput("RGB image must be uint8, got %s" % img.dtype)
    return img


def ground(rgb: Any, cloud_camera: Any, phrases: Sequence[str],
           backend: Union[str, Any] = "oracle", segmentation: Optional[Any] = None,
           objects: Optional[Iterable[Any]] = None, min_points: int = 10,
           params: Optional[GroundingParams] = None, intent: str = "identify") -> GroundingResult:
    """Ground every phrase of one command in one frame: best detection per phrase, its mask's
    valid points of the organized cloud, and the phrases not found.

    backend: a loaded backend (``make_backend``) or a backend name (loaded here with ``params``
    or the defaults: fine for the oracle, slow for transformers: load once and pass it).
    segmentation / objects: for the oracle (body id per pixel; {id, name, description} table).
    min_points: detections with fewer valid points than this go to ``not_found``.
    intent: "identify" (one object per phrase or none; what a DISABLE needs) or "enable" (the
    phrases become obstacles: with the pixels backend, a phrase that several segments may mean
    grounds every one of them, each its own detection with ``candidate`` k and obstacle id
    ``key`` = phrase, phrase#2, ...: obstacles only grow; other backends answer as identify).
    Raises BadInput for malformed inputs (shapes, dtypes, no phrase).
    """
    t0 = time.perf_counter()
    img = check_image(rgb)
    cloud = check_organized_cloud(cloud_camera)
    if cloud.shape[:2] != img.shape[:2]:
        raise BadInput("image is %dx%d px but the organized cloud is %dx%d: they must be "
                       "registered pixel for pixel" % (img.shape[1], img.shape[0],
                                                       cloud.shape[1], cloud.shape[0]))
    wanted = phrase_utils.check_phrases(phrases)
    if isinstance(backend, str):
        p = params or GroundingParams(backend=backend)
        if p.backend != backend:
            p = GroundingParams.from_dict(dict(p.as_dict(), backend=backend))
        backend = make_backend(p, objects)
    kwargs = {}  # type: Dict[str, Any]
    if getattr(backend, "name", "") == "pixels":
        kwargs = {"cloud": cloud, "intent": intent}
        if objects is not None:
            kwargs["objects"] = known_objects(objects)
    elif getattr(backend, "name", "") == "oracle":
        kwargs = {"segmentation": segmentation}
        if objects is not None:
            kwargs["objects"] = [o if isinstance(o, OracleObject) else None for o in objects]
            if any(o is None for o in kwargs["objects"]):
                kwargs["objects"] = objects_from_config(list(objects))
    t1 = time.perf_counter()
    found = backend.detect(img, wanted, **kwargs)
    t2 = time.perf_counter()
    result = GroundingResult(backend=getattr(backend, "name", type(backend).__name__))
    if isinstance(found, tuple):      # (detections, notes): the pixels backend says why
        found, notes = found
        result.notes.extend(notes)
    by_phrase: Dict[str, List[Any]] = {}
    for d in found:
        by_phrase.setdefault(d.phrase, []).append(d)
    view = getattr(backend, "last_view", None) if result.backend == "pixels" else None
    valid = getattr(view, "valid", None)
    if found and (valid is None or valid.shape != cloud.shape[:2]):
        valid = valid_mask(cloud)
    for phrase in wanted:
        dets = by_phrase.get(phrase)
        if not dets:
            result.not_found.append(phrase)
            continue
        kept = 0
        for det in dets:
            points = points_from_mask(cloud, det.mask, valid)
            if points.shape[0] < max(1, int(min_points)):
                result.notes.append("%r: detected (%s, score %.2f) but only %d valid 3-D points"
                                    % (phrase, det.label, det.score, points.shape[0]))
                continue
            kept += 1
            result.detections.append(Detection(phrase=phrase, score=det.score, box=det.box,
                                               mask=det.mask, points=points, label=det.label,
                                               candidate=getattr(det, "candidate", 0)))
        if not kept:
            result.not_found.append(phrase)
    t3 = time.perf_counter()
    result.timings = {"setup": t1 - t0, "detect": t2 - t1, "project": t3 - t2}
    if view is not None:
        result.timings.update({"pixels_" + k: v for k, v in view.timings.items()})
    result.seconds = t3 - t0
    return result
