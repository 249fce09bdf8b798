"""Replay metrics: clearance, contacts, self-contacts, tracking error, solve times.

Per recorded step the replay measures (world frame, metres):

* the smallest distance between the robot's collision geometry (the twin's URDF meshes) and
  each obstacle (every object but the ones being picked, the table included), and the contacts
  (distance <= 0);
* self-contacts: penetrating pairs of non-adjacent robot links (``Twin.self_contacts``, on
  pybullet's convex hulls of the collision meshes), each checked on the true meshes
  (``Twin.mesh_distance``): a contact of the hulls whose meshes stay apart is a hull-only
  contact, reported apart (``self_contacts_hull_only``) and not a self-collision; the hull
  figure is kept beside it (``self_collided_hull``);
* each engaged arm's position error |p_frame - p_ref| and, for the one tracking metric of the
  pilot study, the distance from that arm's REFERENCE position to the nearest obstacle (a
  property of the operator's path, not of the run).

The one tracking metric (docs/sim.md, declared before measuring): per arm, the RMSE of the
error over the instants where no obstacle is within d_i of that arm's reference position,
with avoidance vs without (``away_tracking``).
"""

import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.sim.twin.robot import Twin

# a carried object "collides" when it sinks deeper than this into another one (m): it was
# resting on the table when picked up, and the hand's tremor may graze the surface
PAYLOAD_SLACK_M = 0.005
SIDES = ("left", "right")


@dataclass
class Sample:
    """One recorded step."""

    t: float  # s
    clearance_m: float  # min over obstacles, m (< 0: penetration)
    nearest: str  # the obstacle of that clearance
    named_clearance_m: float  # min over the named (avoided) obstacles, m
    tracking_error_m: Dict[str, float]  # per engaged arm, m
    positions: Dict[str, Tuple[float, float, float]]  # per arm, the frame's world position, m
    references: Dict[str, Tuple[float, float, float]]  # per arm, the reference position, m
    # the controller's constraint report of the step (None: no controller report)
    constraints: Optional[Dict[str, int]] = None
    # per engaged arm: distance from the reference position to the nearest obstacle, m
    # (capped at RunMetrics.reference_query_m)
    reference_clearance_m: Dict[str, float] = field(default_factory=dict)
    self_contact: bool = False  # two non-adjacent robot links penetrate
    # the controller's status of the step solved after this sample (None: no controller report)
    status: Optional[str] = None


@dataclass
class RunMetrics:
    """Accumulates samples and contact events over a replay."""

    obstacles: List[str]
    named: List[str] = field(default_factory=list)  # the obstacles the speech names
    reference_query_m: float = 0.15  # reference clearances are measured up to this (d_i), m
    samples: List[Sample] = field(default_factory=list)
    contact_events: List[Dict[str, object]] = field(default_factory=list)
    self_contact_events: List[Dict[str, object]] = field(default_factory=list)
    self_contact_hull_events: List[Dict[str, object]] = field(default_factory=list)
    solve_us: List[float] = field(default_factory=list)
    payload_events: List[Dict[str, object]] = field(default_factory=list)
    min_self_distance_m: float = 0.0  # deepest self penetration seen (<= 0), m
    _touching: Dict[Tuple[str, str], bool] = field(default_factory=dict)
    _self_touching: Dict[Tuple[str, str], bool] = field(default_factory=dict)
    _payload_touching: Dict[Tuple[str, str], bool] = field(default_factory=dict)

    def record(self, twin: Twin, t: float, frames: Dict[str, str],
               references: Dict[str, Optional[np.ndarray]]) -> Sample:
        """Measure the twin now and append a Sample (and any new contact)."""
        closest = twin.closest(self.obstacles)
        nearest, clearance = "", twin.params.clearance_query_m
        for name, (dist, _link) in closest.items():
            if dist < clearance:
                nearest, clearance = name, dist
        touching = {}
        if clearance <= 0.0:
            for c in twin.contacts(self.obstacles):
                key = (c.object, c.link)
                touching[key] = True
                if key not in self._touching:
                    self.contact_events.append({"t": round(t, 3), "object": c.object,
                                                "link": c.link,
                                                "depth_m": round(-c.distance_m, 4)})
        self._touching = touching
        self_touching = {}
        for c in twin.self_contacts():
            key = (c.object, c.link)
            mesh = twin.mesh_distance(c.object, c.link) if hasattr(twin, "mesh_distance") \
                else None
            real = mesh is None or mesh <= 0.0  # the true meshes touch too (or cannot say)
            was = self._self_touching.get(key)
            self_touching[key] = real or bool(was)
            if real:
                self.min_self_distance_m = min(self.min_self_distance_m, c.distance_m)
            event = {"t": round(t, 3), "links": [c.object, c.link],
                     "depth_m": round(-c.distance_m, 4),
                     "mesh_distance_m": None if mesh is None else round(mesh, 4)}
            if was is None:
                self.self_contact_hull_events.append(event)
            if real and not was:
                self.self_contact_events.append(event)
        self._self_touching = self_touching
        payload = {}
        for held, _ in twin.held.values():
            for name in self.obstacles:
                if name == held or name not in twin.object_ids:
                    continue
                pts = twin.p.getClosestPoints(twin.object_ids[held], twin.object_ids[name],
                                              distance=0.0, physicsClientId=twin.client)
                if any(pt[8] <= -PAYLOAD_SLACK_M for pt in pts):
                    payload[(held, name)] = True
                    if (held, name) not in self._payload_touching:
                        self.payload_events.append({"t": round(t, 3), "payload": held,
                                                    "object": name})
        self._payload_touching = payload
        errors, positions, refs, ref_clear = {}, {}, {}, {}
        static = [n for n in self.obstacles if n not in {h for h, _ in twin.held.values()}]
        for side, ref in references.items():
            pos, _ = twin.link_pose(frames[side])
            positions[side] = tuple(float(v) for v in pos)
            if ref is not None:
                refs[side] = tuple(float(v) for v in ref)
                errors[side] = float(np.linalg.norm(pos - ref))
                ref_clear[side] = twin.point_clearance(ref, static, self.reference_query_m)
        named = [closest[n][0] for n in self.named if n in closest]
        named_clearance = min(named) if named else clearance
        sample = Sample(t, clearance, nearest, named_clearance, errors, positions, refs,
                        reference_clearance_m=ref_clear,
                        self_contact=any(self_touching.values()))
        self.samples.append(sample)
        return sample

    def summary(self) -> Dict[str, object]:
        """collided, contacts, self-contacts, min_clearance_m, tracking_rmse_m, steps, ..."""
        clearances = [s.clearance_m for s in self.samples]
        errors = [e for s in self.samples for e in s.tracking_error_m.values()]
        worst = int(np.argmin(clearances)) if clearances else -1
        objects_hit = sorted({str(e["object"]) for e in self.contact_events})
        out = {
            "collided": bool(self.contact_events),
            "contacts": len(self.contact_events),
            "objects_hit": objects_hit,
            "contact_events": self.contact_events[:50],
            "self_collided": bool(self.self_contact_events),
            "self_contacts": len(self.self_contact_events),
            "self_contact_events": self.self_contact_events[:20],
            "self_contact_depth_max_m": round(-self.min_self_distance_m, 4),
            "self_collided_hull": bool(self.self_contact_hull_events),
            "self_contacts_hull_only": sum(1 for e in self.self_contact_hull_events
                                           if e["mesh_distance_m"] is not None
                                           and e["mesh_distance_m"] > 0.0),
            "self_contact_hull_events": self.self_contact_hull_events[:20],
            "min_clearance_m": round(float(min(clearances)), 4) if clearances else None,
            "min_clearance_object": self.samples[worst].nearest if worst >= 0 else None,
            "min_clearance_t": round(self.samples[worst].t, 3) if worst >= 0 else None,
            "tracking_rmse_m": _rms(errors),
            "tracking_max_m": round(float(max(errors)), 4) if errors else None,
            "steps": len(self.samples),
            # the carried object touching another one (not counted in "collided": the robot)
            "payload_collided": bool(self.payload_events),
            "payload_contact_events": self.payload_events[:20],
        }
        return out


def note_constraints(metrics: RunMetrics, counts: Optional[Dict[str, int]]) -> None:
    """Attach the controller's constraint counts of the step just solved to the last sample."""
    if metrics.samples and counts is not None:
        metrics.samples[-1].constraints = dict(counts)


def away_tracking(with_av: RunMetrics, without: RunMetrics,
                  d_influence_m: float) -> Dict[str, object]:
    """THE tracking metric: per arm, RMSE of |p_frame - p_ref| over the instants where no
    obstacle is within ``d_influence_m`` of that arm's reference position, with avoidance vs
    without, and the ratio with / without (per arm and pooled over both arms).

    Both runs replay the same references at the same instants (the reactive operator's
    recording replayed without avoidance, or one scripted path both ways); an instant counts
    when both runs have it and the reference (same in both, checked to 1 mm) is away in both.
    """
    out: Dict[str, object] = {"d_influence_m": d_influence_m}
    pooled_w: List[float] = []
    pooled_wo: List[float] = []
    by_t = {round(s.t, 6): s for s in without.samples}
    for side in SIDES:
        ew: List[float] = []
        ewo: List[float] = []
        for a in with_av.samples:
            b = by_t.get(round(a.t, 6))
            if b is None or side not in a.tracking_error_m or side not in b.tracking_error_m:
                continue
            if np.linalg.norm(np.subtract(a.references[side], b.references[side])) > 1e-3:
                continue
            if min(a.reference_clearance_m.get(side, 0.0),
                   b.reference_clearance_m.get(side, 0.0)) < d_influence_m - 1e-9:
                continue
            ew.append(a.tracking_error_m[side])
            ewo.append(b.tracking_error_m[side])
        w, wo = _rms(ew), _rms(ewo)
        out[side] = {"instants": len(ew), "rmse_m": w, "rmse_without_m": wo,
                     "ratio": round(w / wo, 3) if w is not None and wo else None}
        pooled_w += ew
        pooled_wo += ewo
    w, wo = _rms(pooled_w), _rms(pooled_wo)
    out.update({"instants": len(pooled_w), "rmse_m": w, "rmse_without_m": wo,
                "ratio": round(w / wo, 3) if w is not None and wo else None})
    return out


def _rms(values: Sequence[float]) -> Optional[float]:
    if not values:
        return None
    return round(math.sqrt(float(np.mean(np.square(values)))), 6)
