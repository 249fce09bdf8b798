"""Replay metrics: clearance to the obstacles, contacts, tracking error, solve times.

Per step the replay records the smallest distance (m) between the robot's collision geometry
and each obstacle (every object but the one being picked), the contacts (distance <= 0), and
the position error (m) between each engaged arm's reference and its frame (world frame).
"""

import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.sim.twin import Twin

# samples farther than this from every named obstacle count as "away from obstacles" (m)
FREE_SPACE_M = 0.10
# a carried object "collides" when it sinks deeper than this into another one (m): it was
# resting on the table when picked up, and the hand's tremor may graze the surface
PAYLOAD_SLACK_M = 0.005


@dataclass
class Sample:
    """One replay step."""

    t: float  # s
    clearance_m: float  # min over obstacles, m (< 0: penetration)
    nearest: str  # the obstacle of that clearance
    named_clearance_m: float  # min over the named (avoided) obstacles, m
    tracking_error_m: Dict[str, float]  # per engaged arm, m
    positions: Dict[str, Tuple[float, float, float]]  # per arm, the frame's world position, m
    references: Dict[str, Tuple[float, float, float]]  # per arm, the reference position, m


@dataclass
class RunMetrics:
    """Accumulates samples and contact events over a replay."""

    obstacles: List[str]
    named: List[str] = field(default_factory=list)  # the obstacles the speech names
    samples: List[Sample] = field(default_factory=list)
    contact_events: List[Dict[str, object]] = field(default_factory=list)
    solve_us: List[float] = field(default_factory=list)
    payload_events: List[Dict[str, object]] = field(default_factory=list)
    _touching: Dict[Tuple[str, str], bool] = field(default_factory=dict)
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
        errors, positions, refs = {}, {}, {}
        for side, ref in references.items():
            pos, _ = twin.link_pose(frames[side])
            positions[side] = tuple(float(v) for v in pos)
            if ref is not None:
                refs[side] = tuple(float(v) for v in ref)
                errors[side] = float(np.linalg.norm(pos - ref))
        named = [closest[n][0] for n in self.named if n in closest]
        named_clearance = min(named) if named else clearance
        sample = Sample(t, clearance, nearest, named_clearance, errors, positions, refs)
        self.samples.append(sample)
        return sample

    def summary(self) -> Dict[str, object]:
        """collided, contacts, min_clearance_m, tracking_rmse_m (+ away from obstacles), steps."""
        clearances = [s.clearance_m for s in self.samples]
        errors = [e for s in self.samples for e in s.tracking_error_m.values()]
        free = [e for s in self.samples if s.named_clearance_m >= FREE_SPACE_M
                for e in s.tracking_error_m.values()]
        worst = int(np.argmin(clearances)) if clearances else -1
        out = {
            "collided": bool(self.contact_events),
            "contacts": len(self.contact_events),
            "contact_events": self.contact_events[:50],
            "min_clearance_m": round(float(min(clearances)), 4) if clearances else None,
            "min_clearance_object": self.samples[worst].nearest if worst >= 0 else None,
            "min_clearance_t": round(self.samples[worst].t, 3) if worst >= 0 else None,
            "tracking_rmse_m": _rms(errors),
            "tracking_rmse_free_m": _rms(free),
            "tracking_max_m": round(float(max(errors)), 4) if errors else None,
            "steps": len(self.samples),
            # the carried object touching another one (not counted in "collided": the robot)
            "payload_collided": bool(self.payload_events),
            "payload_contact_events": self.payload_events[:20],
        }
        return out


def paired_free_tracking(reference: RunMetrics, other: RunMetrics,
                         free_m: float = FREE_SPACE_M) -> Dict[str, Optional[float]]:
    """Tracking RMSE (m) of both runs at the same instants: those where ``reference`` (the run
    without avoidance, i.e. the robot following the operator exactly) keeps every named
    obstacle at least ``free_m`` away."""
    ref_errors, other_errors = [], []
    for a, b in zip(reference.samples, other.samples):
        if a.named_clearance_m >= free_m and abs(a.t - b.t) < 1e-9:
            ref_errors.extend(a.tracking_error_m.values())
            other_errors.extend(b.tracking_error_m.values())
    return {"samples": len(ref_errors), "without_m": _rms(ref_errors),
            "with_m": _rms(other_errors)}


def _rms(values: Sequence[float]) -> Optional[float]:
    if not values:
        return None
    return round(math.sqrt(float(np.mean(np.square(values)))), 5)
