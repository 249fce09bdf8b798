"""The bridge's own kinematic tree (C++, urdfdom + Eigen) against pinocchio, the oracle.

1000 random configurations of the 20 generalized coordinates (planar base + torso + arms + head):
link poses and world-aligned frame Jacobians agree within 1e-9.
"""

import numpy as np
import pinocchio as pin
import pytest

import safe_teleop_core
from safe_teleop import robot_model

LINKS = ["hand_left_grasping_frame", "hand_right_grasping_frame", "arm_left_4_link",
         "arm_right_6_link", "torso_lift_link", "head_2_link", "xtion_rgb_optical_frame",
         "base_link"]


@pytest.fixture(scope="module")
def models():
    urdf = robot_model.urdf_text(uri_style="package")
    ctl = safe_teleop_core.Controller(urdf, safe_teleop_core.ControllerParams())
    root = pin.JointModelComposite(pin.JointModelPX())
    root.addJoint(pin.JointModelPY())
    root.addJoint(pin.JointModelRZ())
    model = pin.buildModelFromXML(urdf, root)
    return ctl, model


def _pin_q(ctl, model, q):
    """Pinocchio configuration for the controller's q (other joints at 0, continuous at (1, 0))."""
    qp = pin.neutral(model)
    qp[0:3] = q[0:3]
    for i, name in enumerate(ctl.joint_names()[3:], start=3):
        jid = model.getJointId(name)
        assert model.joints[jid].nq == 1, name
        qp[model.joints[jid].idx_q] = q[i]
    return qp


def test_joint_names_and_limits(models):
    ctl, model = models
    names = ctl.joint_names()
    assert names[:3] == ["base_x", "base_y", "base_yaw"]
    assert names[3] == "torso_lift_joint" and len(names) == 20
    lower, upper = ctl.lower_limits(), ctl.upper_limits()
    for i, name in enumerate(names[3:], start=3):
        jid = model.getJointId(name)
        margin = ctl.params.position_margin
        assert lower[i] == pytest.approx(model.lowerPositionLimit[model.joints[jid].idx_q] + margin)
        assert upper[i] == pytest.approx(model.upperPositionLimit[model.joints[jid].idx_q] - margin)


def test_fk_and_jacobians_match_pinocchio(models):
    ctl, model = models
    data = model.createData()
    rng = np.random.default_rng(7)
    lo, hi = ctl.lower_limits(), ctl.upper_limits()
    lo[:3], hi[:3] = [-3.0, -3.0, -np.pi], [3.0, 3.0, np.pi]
    frame_ids = {name: model.getFrameId(name) for name in LINKS}
    worst_pose, worst_jac = 0.0, 0.0
    for _ in range(1000):
        q = rng.uniform(lo, hi)
        qp = _pin_q(ctl, model, q)
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        pin.computeJointJacobians(model, data, qp)
        for name, fid in frame_ids.items():
            T = ctl.link_pose(q, name)
            worst_pose = max(worst_pose, np.abs(T - data.oMf[fid].homogeneous).max())
            J = ctl.link_jacobian(q, name)
            Jp = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            cols = [model.joints[model.getJointId(n)].idx_v for n in ctl.joint_names()[3:]]
            Jref = np.hstack([Jp[:, 0:3], Jp[:, cols]])
            worst_jac = max(worst_jac, np.abs(J - Jref).max())
    assert worst_pose < 1e-9
    assert worst_jac < 1e-9


def test_bad_input_is_value_error(models):
    ctl, _ = models
    with pytest.raises(ValueError, match="entries"):
        ctl.link_pose(np.zeros(5), "base_link")
    with pytest.raises(ValueError, match="unknown link"):
        ctl.link_pose(np.zeros(ctl.dof), "no_such_link")
    with pytest.raises(ValueError):
        safe_teleop_core.Controller("<robot", safe_teleop_core.ControllerParams())
    params = safe_teleop_core.ControllerParams()
    params.controlled_joints = ["no_such_joint"]
    with pytest.raises(ValueError, match="no_such_joint"):
        safe_teleop_core.Controller(robot_model.urdf_text(uri_style="package"), params)
