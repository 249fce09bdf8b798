"""NO-AVOIDANCE BASELINE: straight kinematic tracking of the operator with pinocchio DLS IK.

This is not the project's controller (that is the C++ whole-body QP, reached through the
``safe_teleop_core`` pybind module). It is the reference "what happens when the robot just
follows the operator": each arm's 7 joints follow the operator's pose reference with damped
least squares, no obstacle, self-collision or posture terms. The tests and ``replay`` use it to
show that the synthetic operator's paths collide when nothing avoids the obstacles.

Frames: the operator's poses are world-frame poses of ``operator.frames[side]``; pinocchio's
model is rooted at ``base_footprint``, placed in the world by the scene's base pose.
"""

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from safe_teleop import robot_model
from safe_teleop.errors import BadInput
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.scenes.scene import Reference

ARM_JOINTS = {side: ["arm_%s_%d_joint" % (side, i) for i in range(1, 8)]
              for side in ("left", "right")}


def load_pinocchio_model(model: str = "tiago_dual"):
    """pinocchio Model of the robot (fixed base at base_footprint)."""
    import pinocchio

    return pinocchio.buildModelFromUrdf(str(robot_model.urdf_path(model)))


def base_matrix(base: Sequence[float]) -> np.ndarray:
    """T_world_base (4x4) for a planar base pose [x (m), y (m), yaw (rad)]."""
    x, y, yaw = base
    T = np.eye(4)
    T[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
    T[:2, 3] = [x, y]
    return T


@dataclass
class IKParams:
    """Damped least-squares tracking gains."""

    gain_per_s: float = 10.0  # Cartesian error gain K (1/s)
    damping: float = 0.05  # DLS damping lambda (m-equivalent)
    orientation_weight: float = 0.3  # weight of the rotation error against position (m/rad)


class PinocchioKinematics:
    """FK and frame Jacobians of the robot via pinocchio, with twin joint names."""

    def __init__(self, model_name: str = "tiago_dual") -> None:
        import pinocchio

        self.pin = pinocchio
        self.model = load_pinocchio_model(model_name)
        self.data = self.model.createData()
        self.q = pinocchio.neutral(self.model)

    def set_positions(self, positions: Dict[str, float]) -> None:
        """Joint positions by name (rad or m); continuous joints take (cos, sin)."""
        for name, value in positions.items():
            if not self.model.existJointName(name):
                continue
            joint = self.model.joints[self.model.getJointId(name)]
            if joint.nq == 2:
                self.q[joint.idx_q:joint.idx_q + 2] = [math.cos(value), math.sin(value)]
            else:
                self.q[joint.idx_q] = value
        self.pin.forwardKinematics(self.model, self.data, self.q)
        self.pin.updateFramePlacements(self.model, self.data)

    def frame_pose(self, frame: str, T_world_base: Optional[np.ndarray] = None) -> np.ndarray:
        """4x4 pose of ``frame`` (world frame when T_world_base is given, else base frame)."""
        if not self.model.existFrame(frame):
            raise BadInput("pinocchio model has no frame %r" % frame)
        T = self.data.oMf[self.model.getFrameId(frame)].homogeneous
        return T if T_world_base is None else T_world_base @ T

    def frame_jacobian(self, frame: str, joints: List[str]) -> np.ndarray:
        """6xN Jacobian (base-frame aligned, linear then angular) of ``frame`` for ``joints``."""
        self.pin.computeJointJacobians(self.model, self.data, self.q)
        J = self.pin.getFrameJacobian(self.model, self.data, self.model.getFrameId(frame),
                                      self.pin.LOCAL_WORLD_ALIGNED)
        cols = [self.model.joints[self.model.getJointId(j)].idx_v for j in joints]
        return J[:, cols]


def rotation_error(R_current: np.ndarray, R_target: np.ndarray) -> np.ndarray:
    """Rotation vector (rad) taking R_current to R_target, expressed in the outer frame."""
    R = R_target @ R_current.T
    cos = max(-1.0, min(1.0, (np.trace(R) - 1.0) / 2.0))
    angle = math.acos(cos)
    if angle < 1e-9:
        return np.zeros(3)
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    norm = np.linalg.norm(axis)
    if norm < 1e-9:  # angle ~ pi: take the axis from the symmetric part
        w, v = np.linalg.eigh((R + np.eye(3)) / 2.0)
        axis = v[:, np.argmax(w)]
        return axis * angle
    return axis / norm * angle


class DLSBaseline:
    """Straight kinematic tracking (the no-avoidance baseline), one step at a time."""

    def __init__(self, kinematics: PinocchioKinematics, base: Sequence[float],
                 frames: Dict[str, str], limits: Dict[str, tuple],
                 params: Optional[IKParams] = None) -> None:
        self.kin = kinematics
        self.T_world_base = base_matrix(base)
        self.R_base_world = self.T_world_base[:3, :3].T
        self.frames = frames
        self.limits = limits  # name -> (lower, upper, velocity)
        self.params = params or IKParams()

    def step(self, positions: Dict[str, float], references: Dict[str, Optional[Reference]],
             dt: float) -> Dict[str, float]:
        """New joint positions (rad) after one DLS step of ``dt`` (s) toward the references."""
        self.kin.set_positions(positions)
        out = dict(positions)
        prm = self.params
        for side, ref in references.items():
            if ref is None or not ref.engaged:
                continue
            joints = ARM_JOINTS[side]
            T = self.kin.frame_pose(self.frames[side], self.T_world_base)
            e_pos = ref.position - T[:3, 3]
            e_rot = rotation_error(T[:3, :3], quat_to_matrix(ref.quaternion))
            v = np.concatenate([ref.linear_velocity + prm.gain_per_s * e_pos,
                                prm.orientation_weight * prm.gain_per_s * e_rot])
            v[:3] = self.R_base_world @ v[:3]
            v[3:] = self.R_base_world @ v[3:]
            J = self.kin.frame_jacobian(self.frames[side], joints)
            J[3:] *= prm.orientation_weight
            v[3:] *= 1.0  # already weighted
            JJt = J @ J.T + (prm.damping ** 2) * np.eye(6)
            dq = J.T @ np.linalg.solve(JJt, v)
            for name, rate in zip(joints, dq):
                lower, upper, vmax = self.limits[name]
                rate = max(-vmax, min(vmax, float(rate)))
                out[name] = min(max(positions[name] + rate * dt, lower), upper)
        return out


def urdf_limits(model: str = "tiago_dual") -> Dict[str, tuple]:
    """name -> (lower, upper, velocity) of every actuated joint, from the URDF."""
    text = robot_model.urdf_path(model).read_text()
    return {j.name: (j.lower, j.upper, j.velocity)
            for j in robot_model.joint_limits_from_urdf(text)}


def solve_ik(kinematics: PinocchioKinematics, positions: Dict[str, float],
             targets: Dict[str, Reference], frames: Dict[str, str], base: Sequence[float],
             iterations: int = 300, dt: float = 0.02) -> Dict[str, float]:
    """Joint positions reaching ``targets`` (world poses of ``frames``) by iterated DLS steps.

    Deterministic (used by the scene generator for the start posture); the result may fall short
    of an unreachable target: check the frame pose afterwards.
    """
    ik = DLSBaseline(kinematics, base, frames, urdf_limits())
    q = dict(positions)
    for _ in range(iterations):
        q = ik.step(q, targets, dt)
    return q
