"""The clutch of one arm: relative mapping from controller motion to the reference.

On engagement at controller pose (p_c0, q_c0) (VR tracking frame) and end-effector pose
(p_e0, q_e0) (world frame), the reference is

    p_r = p_e0 + s * R_wv (p_c - p_c0)
    q_r = (q_wv (q_c q_c0^-1) q_wv^-1) q_e0

with s the position scale and q_wv the rotation from the VR frame to the world frame. At
engagement p_r = p_e0 and q_r = q_e0 exactly, so nothing jumps; each engagement replaces the
anchors (nothing is composed with the previous one), so offsets never accumulate.
"""

from typing import Optional, Tuple

import numpy as np

from safe_teleop import rotations


class Clutch:
    """Anchors and mapping of one arm."""

    def __init__(self, position_scale: float, q_world_vr):
        self.scale = float(position_scale)
        self.q_wv = rotations.normalize(q_world_vr)
        self.R_wv = rotations.to_matrix(self.q_wv)
        self.engaged = False
        self._p_c0: Optional[np.ndarray] = None
        self._q_c0: Optional[np.ndarray] = None
        self._p_e0: Optional[np.ndarray] = None
        self._q_e0: Optional[np.ndarray] = None

    def engage(self, p_ee_world, q_ee_world, p_ctrl_vr, q_ctrl_vr) -> None:
        """Start driving from end-effector pose (world) with the controller at (p, q) (VR)."""
        self._p_e0 = np.asarray(p_ee_world, dtype=float).copy()
        self._q_e0 = rotations.normalize(q_ee_world)
        self._p_c0 = np.asarray(p_ctrl_vr, dtype=float).copy()
        self._q_c0 = rotations.normalize(q_ctrl_vr)
        self.engaged = True

    def disengage(self) -> None:
        self.engaged = False

    def map_pose(self, p_ctrl_vr, q_ctrl_vr) -> Tuple[np.ndarray, np.ndarray]:
        """Reference pose (world) for the controller pose (VR); only while engaged."""
        if not self.engaged:
            raise RuntimeError("Clutch.map_pose called while disengaged")
        dp_vr = np.asarray(p_ctrl_vr, dtype=float) - self._p_c0
        p = self._p_e0 + self.scale * (self.R_wv @ dp_vr)
        dq_vr = rotations.multiply(rotations.normalize(q_ctrl_vr), rotations.conjugate(self._q_c0))
        dq_world = rotations.multiply(rotations.multiply(self.q_wv, dq_vr),
                                      rotations.conjugate(self.q_wv))
        q = rotations.normalize(rotations.multiply(dq_world, self._q_e0))
        return p, rotations.same_hemisphere(q, self._q_e0)

    def map_twist(self, v_ctrl_vr, w_ctrl_vr) -> Tuple[np.ndarray, np.ndarray]:
        """Feedforward (m/s, rad/s, world) of the controller velocity (VR frame, spatial)."""
        return (self.scale * (self.R_wv @ np.asarray(v_ctrl_vr, dtype=float)),
                self.R_wv @ np.asarray(w_ctrl_vr, dtype=float))
