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


GROUPS = ("left", "right", "body")


def link_group(link: str) -> str:
    """"left" / "right" for a link of that arm or hand, "body" for the rest (torso, head,
    base)."""
    for side in ("left", "right"):
        if "_%s_" % side in link or link.endswith("_" + side):
            return side
    return "body"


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
    # the controller's constraint state at this step (None: no controller report, e.g. the
    # ik_baseline or the last sample): counts of velocity-damping pairs tight at the solution
    # (self / obstacle), obstacle pairs in the QP (closer than d_i, capsule distance)
    constraints: Optional[Dict[str, int]] = None
    # min over the named obstacles per link group: "left" / "right" (that arm's and hand's
    # links), "body" (torso, head, base), m
    named_clearance_by_group_m: Dict[str, float] = field(default_factory=dict)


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
        by_group = {g: twin.params.clearance_query_m for g in GROUPS}
        for name in self.named:
            if name not in twin.object_ids or closest.get(name, (0.0, ""))[0] >= \
                    twin.params.clearance_query_m:
                continue
            for pt in twin.p.getClosestPoints(twin.robot, twin.object_ids[name],
                                              distance=twin.params.clearance_query_m,
                                              physicsClientId=twin.client):
                g = link_group(twin.link_name.get(pt[3], ""))
                by_group[g] = min(by_group[g], float(pt[8]))
        sample = Sample(t, clearance, nearest, named_clearance, errors, positions, refs,
                        named_clearance_by_group_m=by_group)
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


def note_constraints(metrics: RunMetrics, counts: Optional[Dict[str, int]]) -> None:
    """Attach the controller's constraint counts of the step just solved to the last sample."""
    if metrics.samples and counts is not None:
        metrics.samples[-1].constraints = dict(counts)


def _constraints_at(run: RunMetrics, i: int) -> Optional[Dict[str, int]]:
    """The controller's constraint report for sample ``i`` (the final sample has no step after
    it: the previous one's report stands for it); None when there is none."""
    c = run.samples[i].constraints
    if c is None and i > 0:
        c = run.samples[i - 1].constraints
    return c


def away_mask(without: RunMetrics, with_av: RunMetrics, d_influence_m: float,
              settle_s: float) -> List[bool]:
    """Per instant: is the run WITH avoidance away from obstacles (the issue's meaning)?

    True at instant t when all of these hold:

    1. the run with avoidance: every robot link (the twin's URDF collision geometry) is at least
       ``d_influence_m`` (d_i) from every named obstacle, and the controller has no obstacle
       pair in its QP (its capsules are farther than d_i from every obstacle mesh);
    2. the reference pose is away too: the run without avoidance, which follows the reference
       to a few mm, keeps every link at least d_i from every named obstacle;
    3. no velocity-damping constraint (self or obstacle pair) was tight at the controller's
       solution at any step in [t - settle_s, t] (the arm has had ``settle_s`` to catch up
       after the last one released it).

    Instants with no controller report count as not away. Both runs are sampled at the same
    instants (lockstep replay of the same operator)."""
    n = min(len(without.samples), len(with_av.samples))
    last_active = -float("inf")
    mask: List[bool] = []
    for i in range(n):
        a, b = without.samples[i], with_av.samples[i]
        c = _constraints_at(with_av, i)
        if c is None:
            mask.append(False)
            continue
        if c.get("active_self", 0) or c.get("active_obstacle", 0):
            last_active = b.t
        ok = (abs(a.t - b.t) < 1e-9
              and a.named_clearance_m >= d_influence_m and b.named_clearance_m >= d_influence_m
              and c.get("obstacle_in_qp", 0) == 0 and b.t - last_active > settle_s + 1e-9)
        mask.append(bool(ok))
    return mask


def away_mask_per_arm(without: RunMetrics, with_av: RunMetrics, d_influence_m: float,
                      settle_s: float, side: str, local: bool = False) -> List[bool]:
    """``away_mask`` for one arm: instants at which that arm's links (twin geometry) are >= d_i
    from every named obstacle in both runs, no obstacle pair of that arm's or the body's
    capsules is in the QP, and no velocity-damping pair was tight for ``settle_s`` -- anywhere
    on the robot, or with ``local`` only pairs touching that arm's or the body's capsules
    (torso, head, base: shared by both arms' chains). The other arm may be next to an obstacle
    meanwhile (its non-tight rows do not change the QP's solution; its tight ones do, through
    the shared torso: ``local`` shows how much)."""
    n = min(len(without.samples), len(with_av.samples))
    last_active = -float("inf")
    mask: List[bool] = []
    for i in range(n):
        a, b = without.samples[i], with_av.samples[i]
        c = _constraints_at(with_av, i)
        if c is None:
            mask.append(False)
            continue
        if local:
            tight = c.get("tight_" + side, 0) or c.get("tight_body", 0)
        else:
            tight = c.get("active_self", 0) or c.get("active_obstacle", 0)
        if tight:
            last_active = b.t
        far = min(a.named_clearance_by_group_m.get(side, a.named_clearance_m),
                  b.named_clearance_by_group_m.get(side, b.named_clearance_m))
        ok = (abs(a.t - b.t) < 1e-9 and far >= d_influence_m
              and c.get("obstacle_in_qp_" + side, 0) == 0
              and c.get("obstacle_in_qp_body", 0) == 0
              and b.t - last_active > settle_s + 1e-9)
        mask.append(bool(ok))
    return mask


def paired_away_tracking_per_arm(without: RunMetrics, with_av: RunMetrics,
                                 d_influence_m: float, settle_s: float, local: bool = False
                                 ) -> Dict[str, Optional[float]]:
    """Like ``paired_away_tracking`` with each arm's error counted at that arm's own away
    instants (``away_mask_per_arm``)."""
    w_errors: List[float] = []
    a_errors: List[float] = []
    instants = 0
    for side in ("left", "right"):
        mask = away_mask_per_arm(without, with_av, d_influence_m, settle_s, side, local)
        for keep, a, b in zip(mask, without.samples, with_av.samples):
            if keep and side in a.tracking_error_m and side in b.tracking_error_m:
                instants += 1
                w_errors.append(a.tracking_error_m[side])
                a_errors.append(b.tracking_error_m[side])
    return _paired(w_errors, a_errors, instants, len(with_av.samples))


def _paired(w_errors: List[float], a_errors: List[float], instants: int,
            total: int) -> Dict[str, Optional[float]]:
    with_m, without_m = _rms(a_errors), _rms(w_errors)
    ratio = (round(with_m / without_m, 3) if with_m is not None and without_m
             else None)
    return {"instants": int(instants), "instants_total": int(total),
            "samples": len(a_errors), "with_m": with_m, "without_m": without_m,
            "ratio": ratio,
            "diff_m": (round(with_m - without_m, 6) if with_m is not None
                       and without_m is not None else None),
            "with_max_m": round(max(a_errors), 5) if a_errors else None,
            "errors_with": a_errors, "errors_without": w_errors}


def paired_away_tracking(without: RunMetrics, with_av: RunMetrics, d_influence_m: float,
                         settle_s: float) -> Dict[str, Optional[float]]:
    """Tracking RMSE (m) of both runs at the instants of ``away_mask`` (the run with avoidance
    away from obstacles, no constraint tight for ``settle_s``), their ratio and difference."""
    mask = away_mask(without, with_av, d_influence_m, settle_s)
    w_errors, a_errors = [], []
    for keep, a, b in zip(mask, without.samples, with_av.samples):
        if keep:
            arms = sorted(set(a.tracking_error_m) & set(b.tracking_error_m))
            w_errors.extend(a.tracking_error_m[s] for s in arms)
            a_errors.extend(b.tracking_error_m[s] for s in arms)
    return _paired(w_errors, a_errors, int(sum(mask)), len(mask))


def _rms(values: Sequence[float]) -> Optional[float]:
    if not values:
        return None
    return round(math.sqrt(float(np.mean(np.square(values)))), 5)
