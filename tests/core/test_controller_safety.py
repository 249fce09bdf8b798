"""Safety of the bridge, measured independently with coal on the robot's capsules.

* A reference that drives the left gripper straight through a box never brings any link closer
  than d_s - 1 mm to the true box; with avoidance off the same reference penetrates it.
* References that cross the two hands never let the hand capsules come closer than d_s - 1 mm.
Kinematic integration q <- q + qdot dt through the pybind module (the C++ controller). The box
run is also measured on the real collision meshes of every link, placed by pinocchio (not the
bridge's kinematics) and measured by coal.
"""

import coal
import numpy as np
import pytest
from coal_oracle import coal_capsule

from safe_teleop import controller as C
from safe_teleop import robot_model

DT = 0.01  # s
MM = 1e-3  # m


def _distance(s1, t1, s2, t2):
    return coal.distance(s1, t1, s2, t2, coal.DistanceRequest(), coal.DistanceResult())


def _robot_box_distance(ctl, q, box, box_tf):
    return min(_distance(*coal_capsule(c["a"], c["b"], c["radius"]), box, box_tf)
               for c in ctl.capsules_at(q))


class _LinkMeshes:
    """Every collision geometry of the URDF (coal), placed with pinocchio's kinematics."""

    def __init__(self, ctl):
        import pinocchio as pin

        self.pin = pin
        path = str(robot_model.urdf_path())
        self.model = pin.buildModelFromUrdf(path)
        self.geom = pin.buildGeomFromUrdf(self.model, path, pin.COLLISION,
                                          package_dirs=[str(robot_model.share_dir())])
        self.data, self.gdata = self.model.createData(), pin.GeometryData(self.geom)
        self.names = ctl.joint_names()

    def distance(self, q, box, box_tf):
        pin = self.pin
        qp = pin.neutral(self.model)
        for i, name in enumerate(self.names[3:], start=3):
            qp[self.model.joints[self.model.getJointId(name)].idx_q] = q[i]
        pin.updateGeometryPlacements(self.model, self.data, self.geom, self.gdata, qp)
        best = np.inf
        for i, obj in enumerate(self.geom.geometryObjects):
            tf = coal.Transform3s(self.gdata.oMg[i].rotation, self.gdata.oMg[i].translation)
            best = min(best, _distance(obj.geometry, tf, box, box_tf))
        return best


def _drive_through_box(avoidance, meshes=None):
    ctl = C.make_controller(C.load_params(avoidance=avoidance))
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    centre, size = TL[:3, 3] + [0.30, 0.0, 0.0], np.array([0.15, 0.15, 0.15])
    V, F = C.box_mesh(centre, size)
    ctl.set_obstacle("box", V, F)
    box, box_tf = coal.Box(*size), coal.Transform3s()
    box_tf.setTranslation(centre)
    ctl.set_reference("right", TR, np.zeros(6), True)
    speed, travel = 0.2, 0.6  # m/s, m: the reference ends beyond the box
    closest, closest_mesh, statuses = np.inf, np.inf, set()
    for k in range(int(4.0 / DT)):
        s = min(speed * k * DT, travel)
        ref = TL.copy()
        ref[:3, 3] += [s, 0.0, 0.0]
        ctl.set_reference("left", ref, np.array([speed if s < travel else 0.0, 0, 0, 0, 0, 0]),
                          True)
        r = ctl.step(q, DT)
        statuses.add(r.status)
        q = q + r.qdot * DT
        closest = min(closest, _robot_box_distance(ctl, q, box, box_tf))
        if meshes is not None and k % 4 == 0:
            closest_mesh = min(closest_mesh, meshes.distance(q, box, box_tf))
    return closest, statuses, ctl.params.d_safety_m, closest_mesh


def test_gripper_through_box_keeps_safety_distance():
    meshes = _LinkMeshes(C.make_controller())
    closest, statuses, d_s, closest_mesh = _drive_through_box(avoidance=True, meshes=meshes)
    assert statuses == {"ok"}
    assert closest >= d_s - 1 * MM  # the capsules
    assert closest_mesh >= d_s - 1 * MM  # the link meshes themselves
    assert closest < d_s + 5 * MM  # the reference did push the hand up to the safety distance


def test_gripper_through_box_penetrates_without_avoidance():
    closest, statuses, _, _ = _drive_through_box(avoidance=False)
    assert statuses == {"ok"}
    assert closest < 0.0


@pytest.mark.parametrize("avoidance", [True, False])
def test_crossing_hands_keep_capsules_apart(avoidance):
    ctl = C.make_controller(C.load_params(avoidance=avoidance))
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    names = {"hand_left_safety_box", "hand_right_safety_box"}
    closest = np.inf
    duration = 2.0  # s: each hand's reference goes to the other hand's start
    for k in range(int(3.0 / DT)):
        a = min(k * DT / duration, 1.0)
        ref_l, ref_r = TL.copy(), TR.copy()
        ref_l[:3, 3] = (1 - a) * TL[:3, 3] + a * TR[:3, 3]
        ref_r[:3, 3] = (1 - a) * TR[:3, 3] + a * TL[:3, 3]
        ctl.set_reference("left", ref_l, np.zeros(6), True)
        ctl.set_reference("right", ref_r, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        hands = [c for c in ctl.capsules_at(q) if c["name"] in names]
        d = _distance(*coal_capsule(hands[0]["a"], hands[0]["b"], hands[0]["radius"]),
                      *coal_capsule(hands[1]["a"], hands[1]["b"], hands[1]["radius"]))
        closest = min(closest, d)
    if avoidance:
        assert closest >= ctl.params.d_safety_m - 1 * MM
    else:
        assert closest < 0.0  # the test is not vacuous: without avoidance they collide


def test_random_reaching_keeps_self_distance():
    """30 random pairs of hand targets (3000 steps): always solvable, never below d_s - 1 mm."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    rng = np.random.default_rng(0)
    T0 = [ctl.link_pose(q, link) for link in ("hand_left_grasping_frame",
                                               "hand_right_grasping_frame")]
    targets = [T.copy() for T in T0]
    closest = np.inf
    for k in range(3000):
        if k % 100 == 0:
            for i in range(2):
                targets[i] = T0[i].copy()
                targets[i][:3, 3] += rng.uniform([-0.2, -0.5, -0.3], [0.3, 0.5, 0.3])
        for i, arm in enumerate(("left", "right")):
            ctl.set_reference(arm, targets[i], np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        closest = min(closest, r.min_self_distance_m)
    assert closest >= ctl.params.d_safety_m - 1 * MM


def test_recovers_when_started_inside_the_safety_distance():
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    hand = [c for c in ctl.capsules_at(q) if c["name"] == "hand_left_safety_box"][0]
    # A box whose face is 1 cm from the hand capsule (d_s = 3 cm), in front of it along +x.
    front = max(hand["a"][0], hand["b"][0]) + hand["radius"] + 0.01
    V, F = C.box_mesh([front + 0.05, TL[1, 3], TL[2, 3]], [0.1, 0.3, 0.3])
    ctl.set_obstacle("box", V, F)
    ctl.set_reference("left", TL, np.zeros(6), True)
    distances = []
    for _ in range(100):
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        distances.append(r.min_obstacle_distance_m)
    assert distances[0] < ctl.params.d_safety_m
    assert np.all(np.diff(distances) > -1e-6)  # never closer (up to round-off)
    assert distances[-1] >= ctl.params.d_safety_m - 1 * MM  # pushed back out


def test_per_obstacle_safety_distance():
    """An obstacle with its own d_s (the support surface's 1 cm) lets the hand come to that
    distance and no closer; the global d_s still holds for the others. Measured with coal."""
    ctl = C.make_controller()
    q = C.nominal_q(ctl)
    TL = ctl.link_pose(q, "hand_left_grasping_frame")
    TR = ctl.link_pose(q, "hand_right_grasping_frame")
    centre, size = TL[:3, 3] + [0.30, 0.0, 0.0], np.array([0.15, 0.15, 0.15])
    V, F = C.box_mesh(centre, size)
    own = C.obstacle_d_safety()["support_surface"]
    ctl.set_obstacle("support_surface", V, F, own)
    assert ctl.obstacle_d_safety("support_surface") == pytest.approx(0.01)
    ctl.set_obstacle("far", V + [0.0, 0.0, 3.0], F)
    assert ctl.obstacle_d_safety("far") == ctl.params.d_safety_m
    with pytest.raises(ValueError):
        ctl.set_obstacle("bad", V, F, ctl.params.d_influence_m)
    box, box_tf = coal.Box(*size), coal.Transform3s()
    box_tf.setTranslation(centre)
    ctl.set_reference("right", TR, np.zeros(6), True)
    closest = np.inf
    for k in range(int(4.0 / DT)):
        s = min(0.2 * k * DT, 0.6)
        ref = TL.copy()
        ref[:3, 3] += [s, 0.0, 0.0]
        ctl.set_reference("left", ref, np.zeros(6), True)
        r = ctl.step(q, DT)
        assert r.status == "ok", r.message
        q = q + r.qdot * DT
        closest = min(closest, _robot_box_distance(ctl, q, box, box_tf))
    assert own - 1 * MM <= closest < own + 5 * MM  # down to its own d_s, not the global 3 cm
