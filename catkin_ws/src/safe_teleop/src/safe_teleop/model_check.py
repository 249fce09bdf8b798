"""Read the actuated joints and limits of a URDF through each library that loads it.

pinocchio (the kinematics oracle), pybullet (the twin) and urdfdom (the C++ bridge, through
the ``safe_teleop_core`` pybind11 module) must agree on the robot they load: same actuated joints,
same position, velocity and effort limits. ``compare`` lists every disagreement.
"""

import math
from pathlib import Path
from typing import Dict, List

from safe_teleop.native_output import import_quietly
from safe_teleop.robot_model import JointLimit

INF = float("inf")
Limits = Dict[str, JointLimit]


def limits_pinocchio(urdf_file: Path) -> Limits:
    """Actuated joints as pinocchio builds them (continuous joints have nq = 2, no bounds)."""
    import pinocchio

    model = pinocchio.buildModelFromUrdf(str(urdf_file))
    out = {}
    for jid in range(1, model.njoints):
        joint = model.joints[jid]
        short = joint.shortname()
        name = model.names[jid]
        iq, iv = joint.idx_q, joint.idx_v
        if joint.nq == 2 and joint.nv == 1:  # unbounded revolute (URDF continuous)
            jtype, lower, upper = "continuous", -INF, INF
        else:
            jtype = "prismatic" if "JointModelP" in short else "revolute"
            lower, upper = float(model.lowerPositionLimit[iq]), float(model.upperPositionLimit[iq])
        out[name] = JointLimit(name, jtype, lower, upper, float(model.velocityLimit[iv]),
                               float(model.effortLimit[iv]))
    return out


def limits_pybullet(urdf_file: Path) -> Limits:
    """Actuated joints as pybullet loads them (a URDF with absolute mesh paths)."""
    pybullet = import_quietly("pybullet")

    client = pybullet.connect(pybullet.DIRECT)
    try:
        body = pybullet.loadURDF(str(urdf_file), useFixedBase=True, physicsClientId=client)
        out = {}
        for j in range(pybullet.getNumJoints(body, physicsClientId=client)):
            info = pybullet.getJointInfo(body, j, physicsClientId=client)
            name, btype = info[1].decode(), info[2]
            if btype not in (pybullet.JOINT_REVOLUTE, pybullet.JOINT_PRISMATIC):
                continue
            lower, upper = float(info[8]), float(info[9])
            if btype == pybullet.JOINT_REVOLUTE and lower > upper:  # pybullet's "no limit"
                jtype, lower, upper = "continuous", -INF, INF
            else:
                jtype = "revolute" if btype == pybullet.JOINT_REVOLUTE else "prismatic"
            out[name] = JointLimit(name, jtype, lower, upper, float(info[11]), float(info[10]))
        return out
    finally:
        pybullet.disconnect(client)


def limits_urdfdom(urdf_text: str) -> Limits:
    """Actuated joints as the C++ core (urdfdom) parses them."""
    import safe_teleop_core

    out = {}
    for j in safe_teleop_core.joint_limits_from_urdf(urdf_text):
        out[j.name] = JointLimit(j.name, j.type, j.lower, j.upper, j.velocity, j.effort)
    return out


def _same(a: float, b: float, tol: float) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= tol


def compare(reference: Limits, other: Limits, label: str, tol: float = 1e-9,
            check_velocity: bool = True, check_effort: bool = True) -> List[str]:
    """Disagreements of ``other`` with ``reference`` as readable lines (empty when they agree).

    A velocity or effort of 0 in the reference means "not given in the URDF"; loaders fill
    those with their own defaults (pinocchio: inf), so they are not compared.
    """
    problems = []
    missing = sorted(set(reference) - set(other))
    extra = sorted(set(other) - set(reference))
    if missing:
        problems.append("%s lacks joints: %s" % (label, ", ".join(missing)))
    if extra:
        problems.append("%s has extra joints: %s" % (label, ", ".join(extra)))
    for name in sorted(set(reference) & set(other)):
        ref, got = reference[name], other[name]
        fields = [("type", ref.type == got.type),
                  ("lower", _same(ref.lower, got.lower, tol)),
                  ("upper", _same(ref.upper, got.upper, tol))]
        if check_velocity and ref.velocity > 0:
            fields.append(("velocity", _same(ref.velocity, got.velocity, tol)))
        if check_effort and ref.effort > 0:
            fields.append(("effort", _same(ref.effort, got.effort, tol)))
        for field, ok in fields:
            if not ok:
                problems.append("%s %s.%s: %r != %r" % (label, name, field,
                                                       getattr(got, field), getattr(ref, field)))
    return problems
