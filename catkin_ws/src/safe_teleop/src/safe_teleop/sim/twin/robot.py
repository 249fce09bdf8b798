"""The pybullet twin of the TIAGo++: robot + static scene objects, kinematic, headless.

The twin is kinematic: commanded joint positions are applied with ``resetJointState`` (clamped
to the URDF limits and, optionally, to the joint velocity limits over one step), the base pose
integrates the commanded planar twist. There is no dynamics, so a run is deterministic.

Contacts and clearances are measured between the robot's own collision geometry from the URDF
(pybullet uses the convex hull of each collision mesh; NOT the controller's capsules) and the
scene objects, with ``getClosestPoints``: a negative distance is a penetration depth.

Frames: world (scene frame, z up); ``base_footprint`` is the robot's root link, placed at
``scene.robot.base = [x, y, yaw]`` on the floor (z = 0).
"""

import math
import os
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop import robot_model
from safe_teleop.errors import BadInput
from safe_teleop.native_output import import_quietly, stdout_silenced
from safe_teleop.rotations import from_matrix as matrix_to_quat
from safe_teleop.rotations import from_yaw
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.scenes.scene import ObjectSpec, Scene

# Hey5 hand joints driven by the gripper command (fraction closed in [0, 1] times their upper
# limit). The hand has no <mimic> tags, so the twin moves the finger flex joints itself.
HAND_FLEX_TOKENS = ("_flex_", "_virtual_")

_URDF_CACHE: Dict[str, str] = {}


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF rotation Rz(yaw) Ry(pitch) Rx(roll) (rad)."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def fixed_link_offsets(urdf: str) -> Dict[str, Tuple[str, np.ndarray]]:
    """For every link hung on fixed joints: (nearest ancestor that is not, T_ancestor_link 4x4).

    pybullet can only hold 128 links per body; the TIAGo++ has 130, so the twin loads it with
    URDF_MERGE_FIXED_LINKS and finds fixed frames (tool links, the camera) from these offsets.
    """
    root = ET.fromstring(urdf)
    parent: Dict[str, Tuple[str, np.ndarray]] = {}
    for joint in root.findall("joint"):
        if joint.get("type") != "fixed":
            continue
        origin = joint.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None
                                  else "0 0 0").split()]
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None
                                  else "0 0 0").split()]
        T = np.eye(4)
        T[:3, :3] = rpy_matrix(*rpy)
        T[:3, 3] = xyz
        parent[joint.find("child").get("link")] = (joint.find("parent").get("link"), T)
    out = {}
    for link in parent:
        anchor, T = link, np.eye(4)
        while anchor in parent:
            up, T_up = parent[anchor]
            T = T_up @ T
            anchor = up
        out[link] = (anchor, T)
    return out


def pybullet_module():
    """pybullet, imported with its stdout banner suppressed."""
    return import_quietly("pybullet")


def _urdf_file(model: str) -> str:
    """A temp file with the model's URDF (absolute mesh paths), written once per process."""
    path = _URDF_CACHE.get(model)
    if path and os.path.isfile(path):
        return path
    handle, path = tempfile.mkstemp(prefix="safe_teleop_%s_" % model, suffix=".urdf")
    with os.fdopen(handle, "w") as out:
        out.write(robot_model.urdf_text(model, uri_style="path"))
    _URDF_CACHE[model] = path
    return path


@dataclass
class TwinParams:
    """Twin settings (see config/sim.yaml)."""

    rate_hz: float = 50.0  # control/step rate, Hz
    enforce_velocity_limits: bool = True  # clamp each step's joint motion to |v_max| * dt
    clearance_query_m: float = 0.30  # distances beyond this are reported as this value, m
    attach_grasped: bool = True  # a closing hand picks up the nearest small object (bool)
    attach_distance_m: float = 0.12  # ... whose centre is this close to the grasp frame, m

    def validate(self) -> "TwinParams":
        if not (math.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise BadInput("twin rate_hz must be a positive number, got %r" % self.rate_hz)
        if not (math.isfinite(self.clearance_query_m) and self.clearance_query_m > 0):
            raise BadInput("twin clearance_query_m must be > 0, got %r" % self.clearance_query_m)
        return self


@dataclass
class Contact:
    """A robot link touching or penetrating an object (distance <= 0, m; world frame)."""

    object: str
    link: str
    distance_m: float
    position_on_robot: Tuple[float, float, float]
    position_on_object: Tuple[float, float, float]


@dataclass
class JointInfo:
    """One movable pybullet joint of the robot."""

    index: int
    name: str
    lower: float  # rad or m (-inf for continuous)
    upper: float
    velocity: float  # rad/s or m/s


class Twin:
    """One headless pybullet world with the robot and the scene's objects."""

    def __init__(self, scene: Scene, params: Optional[TwinParams] = None) -> None:
        self.p = pybullet_module()
        self.params = (params or TwinParams()).validate()
        self.scene = scene
        self.dt = 1.0 / self.params.rate_hz
        self.client = self.p.connect(self.p.DIRECT)
        p, c = self.p, self.client
        urdf_file = _urdf_file(scene.robot.model)
        with stdout_silenced():
            # self-collision on (parents excluded) so that performCollisionDetection reports
            # link-link contacts for self_contacts(); contacts with objects are unaffected
            self.robot = p.loadURDF(urdf_file, useFixedBase=True,
                                    flags=(p.URDF_MERGE_FIXED_LINKS | p.URDF_USE_SELF_COLLISION
                                           | p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT),
                                    physicsClientId=c)
        if self.robot < 0:
            raise BadInput("pybullet could not load %s" % urdf_file)
        with open(urdf_file) as handle:
            self.fixed_offsets = fixed_link_offsets(handle.read())
        self.joints: Dict[str, JointInfo] = {}
        self.link_index: Dict[str, int] = {p.getBodyInfo(self.robot, physicsClientId=c)[0]
                                           .decode(): -1}
        for j in range(p.getNumJoints(self.robot, physicsClientId=c)):
            info = p.getJointInfo(self.robot, j, physicsClientId=c)
            self.link_index[info[12].decode()] = j
            if info[2] in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC):
                lower, upper = float(info[8]), float(info[9])
                if lower > upper:  # pybullet's "no limit" (continuous joint)
                    lower, upper = -math.inf, math.inf
                self.joints[info[1].decode()] = JointInfo(j, info[1].decode(), lower, upper,
                                                          float(info[11]))
        self.link_name = {v: k for k, v in self.link_index.items()}
        self.link_parent = {j: p.getJointInfo(self.robot, j, physicsClientId=c)[16]
                            for j in range(p.getNumJoints(self.robot, physicsClientId=c))}
        unknown = sorted(set(scene.robot.joints) - set(self.joints))
        if unknown:
            raise BadInput("scene %s: robot.joints: unknown joint(s) %s" % (scene.name,
                                                                             ", ".join(unknown)))
        self.positions: Dict[str, float] = {n: 0.0 for n in self.joints}
        self._synced = False  # pybullet's joints equal self.positions (after the first set)
        self.command: Dict[str, float] = {}
        self.base = np.array(scene.robot.base, dtype=float)  # x (m), y (m), yaw (rad)
        self.base_twist = np.zeros(3)  # vx, vy (m/s, base frame), wz (rad/s)
        self.time_s = 0.0
        self.set_base(self.base)
        self.set_joint_positions({n: scene.robot.joints.get(n, 0.0) for n in self.joints},
                                 limit_velocity=False)
        self._synced = True
        self.command = dict(self.positions)
        self.held: Dict[str, Tuple[str, np.ndarray]] = {}  # side -> (object, T_grasp_object)
        self.objects: Dict[int, ObjectSpec] = {}
        self.object_ids: Dict[str, int] = {}
        for obj in scene.objects:
            body = self._add_object(obj)
            self.objects[body] = obj
            self.object_ids[obj.name] = body
        # link pairs already in contact in the start posture: how the meshes are built, not a
        # contact the motion made (reported as self_contact_excluded)
        self.self_contact_excluded: List[Tuple[str, str]] = []
        self._units = {j: self._unit_of(j) for j in list(self.link_name)}
        # no narrow phase for adjacent pairs (a hand's 25 links among themselves, parent and
        # child): they are never counted, and skipping them makes the check 3x cheaper
        links = sorted(self.link_name)
        for i, a in enumerate(links):
            for b in links[i + 1:]:
                if self.adjacent(a, b):
                    p.setCollisionFilterPair(self.robot, self.robot, a, b, 0, physicsClientId=c)
        self.self_contact_excluded = sorted({(c.object, c.link) for c in self.self_contacts()})
        # an invisible probe sphere for point-to-object distances (reference positions)
        probe_shape = p.createCollisionShape(p.GEOM_SPHERE, radius=1e-4, physicsClientId=c)
        self.probe = p.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=probe_shape,
                                       baseVisualShapeIndex=-1, basePosition=[0, 0, -10],
                                       physicsClientId=c)

    # ----------------------------------------------------------------------------- building
    def _add_object(self, obj: ObjectSpec) -> int:
        p, c = self.p, self.client
        color = list(obj.color)
        if obj.shape == "box":
            half = [s / 2.0 for s in obj.size]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=color,
                                      physicsClientId=c)
        elif obj.shape == "cylinder":
            radius, height = obj.size
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=height,
                                         physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=height,
                                      rgbaColor=color, physicsClientId=c)
        elif obj.shape == "sphere":
            col = p.createCollisionShape(p.GEOM_SPHERE, radius=obj.size[0], physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_SPHERE, radius=obj.size[0], rgbaColor=color,
                                      physicsClientId=c)
        else:
            scale = [obj.scale] * 3
            col = p.createCollisionShape(p.GEOM_MESH, fileName=obj.mesh, meshScale=scale,
                                         physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_MESH, fileName=obj.mesh, meshScale=scale,
                                      rgbaColor=color, physicsClientId=c)
        if col < 0 or vis < 0:
            raise BadInput("object %s: pybullet could not build its %s shape" % (obj.name,
                                                                                 obj.shape))
        return p.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=col,
                                 baseVisualShapeIndex=vis, basePosition=list(obj.pose[:3]),
                                 baseOrientation=list(obj.pose[3:]), physicsClientId=c)

    def close(self) -> None:
        """Disconnect the pybullet client (the twin is unusable afterwards)."""
        if self.client is not None:
            self.p.disconnect(self.client)
            self.client = None

    def __enter__(self) -> "Twin":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------------------- state
    def set_base(self, base: Sequence[float]) -> None:
        """Place base_footprint at planar pose [x (m), y (m), yaw (rad)] in the world."""
        x, y, yaw = (float(v) for v in base)
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise BadInput("base pose must be finite, got %r" % (list(base),))
        self.base = np.array([x, y, yaw])
        self.p.resetBasePositionAndOrientation(self.robot, [x, y, 0.0], from_yaw(yaw),
                                               physicsClientId=self.client)

    def set_joint_positions(self, positions: Dict[str, float], limit_velocity: bool = False,
                            dt: Optional[float] = None) -> List[str]:
        """Set joints (rad or m) now; unknown names are ignored and returned, NaN is BadInput.

        Positions are clamped to the URDF limits; with ``limit_velocity`` each joint moves at
        most ``velocity_limit * dt`` from where it is.
        """
        ignored = []
        step = self.dt if dt is None else dt
        new: Dict[str, float] = {}
        for name, value in positions.items():
            info = self.joints.get(name)
            if info is None:
                ignored.append(name)
                continue
            value = float(value)
            if not math.isfinite(value):
                raise BadInput("joint %s: position must be finite, got %r" % (name, value))
            value = min(max(value, info.lower), info.upper)
            if limit_velocity and info.velocity > 0:
                current = self.positions[name]
                reach = info.velocity * step
                value = min(max(value, current - reach), current + reach)
            new[name] = value
        # one batched reset of the joints that moved (at 500 Hz most of the 101 joints, the
        # fingers, do not; a per-joint resetJointState costs ~30 us each)
        changed = [n for n, v in new.items() if v != self.positions[n] or not self._synced]
        self.positions.update(new)
        if changed:
            self.p.resetJointStatesMultiDof(self.robot, [self.joints[n].index for n in changed],
                                            [[new[n]] for n in changed],
                                            physicsClientId=self.client)
        return ignored

    def set_gripper(self, side: str, closed: float) -> None:
        """Close the Hey5 hand of ``side`` to fraction ``closed`` (0 open, 1 closed)."""
        closed = min(max(float(closed), 0.0), 1.0)
        prefix = "hand_%s_" % side
        targets = {}
        for name, info in self.joints.items():
            if name.startswith(prefix) and any(t in name for t in HAND_FLEX_TOKENS):
                if math.isfinite(info.upper):
                    targets[name] = closed * info.upper
        self.set_joint_positions(targets)
        self.command.update(targets)
        if closed < 0.5:
            self.held.pop(side, None)
        elif self.params.attach_grasped and side not in self.held:
            self._attach(side)

    def _attach(self, side: str) -> None:
        """Hold the small object nearest to the grasp frame (kinematic grasp)."""
        frame = "hand_%s_grasping_frame" % side
        if frame not in self.fixed_offsets and frame not in self.link_index:
            return
        pos, quat = self.link_pose(frame)
        best, name = self.params.attach_distance_m, None
        held = {n for n, _ in self.held.values()}
        for obj in self.scene.objects:
            if obj.name in held or obj.shape == "mesh" or max(obj.size or (1.0,)) > 0.3:
                continue  # furniture and meshes are not picked up
            opos, _ = self.object_pose(obj.name)
            dist = float(np.linalg.norm(opos - pos))
            if dist < best:
                best, name = dist, obj.name
        if name is None:
            return
        T_world_grasp = np.eye(4)
        T_world_grasp[:3, :3], T_world_grasp[:3, 3] = quat_to_matrix(quat), pos
        opos, oquat = self.object_pose(name)
        T_world_object = np.eye(4)
        T_world_object[:3, :3], T_world_object[:3, 3] = quat_to_matrix(oquat), opos
        self.held[side] = (name, np.linalg.inv(T_world_grasp) @ T_world_object)

    def _carry(self) -> None:
        """Move the held objects with their hands."""
        for side, (name, T_grasp_object) in self.held.items():
            pos, quat = self.link_pose("hand_%s_grasping_frame" % side)
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = quat_to_matrix(quat), pos
            T = T @ T_grasp_object
            self.p.resetBasePositionAndOrientation(self.object_ids[name], list(T[:3, 3]),
                                                   list(matrix_to_quat(T[:3, :3])),
                                                   physicsClientId=self.client)

    def command_joints(self, positions: Dict[str, float]) -> List[str]:
        """Store a joint position command (rad or m) applied by the next ``step``.

        Returns the unknown joint names (ignored). NaN or inf is BadInput and changes nothing.
        """
        for name, value in positions.items():
            if not math.isfinite(float(value)):
                raise BadInput("joint %s: command must be finite, got %r" % (name, value))
        ignored = [n for n in positions if n not in self.joints]
        self.command.update({n: float(v) for n, v in positions.items() if n in self.joints})
        return ignored

    def command_base_twist(self, vx: float, vy: float, wz: float) -> None:
        """Planar base velocity command: vx, vy (m/s, base frame), wz (rad/s)."""
        twist = np.array([vx, vy, wz], dtype=float)
        if not np.all(np.isfinite(twist)):
            raise BadInput("base twist must be finite, got %r" % ([vx, vy, wz],))
        self.base_twist = twist

    def step(self, dt: Optional[float] = None) -> None:
        """Advance by ``dt`` (s, default 1/rate_hz): apply the joint command, move the base."""
        dt = self.dt if dt is None else float(dt)
        self.set_joint_positions(self.command, limit_velocity=self.params.enforce_velocity_limits,
                                 dt=dt)
        if np.any(self.base_twist != 0.0):
            x, y, yaw = self.base
            vx, vy, wz = self.base_twist
            c, s = math.cos(yaw), math.sin(yaw)
            self.set_base([x + (c * vx - s * vy) * dt, y + (s * vx + c * vy) * dt, yaw + wz * dt])
        if self.held:
            self._carry()
        self.time_s += dt

    def link_pose(self, link: str) -> Tuple[np.ndarray, np.ndarray]:
        """World pose of a robot link frame: position (m) and quaternion (x y z w)."""
        if link in self.fixed_offsets and link not in self.link_index:
            anchor, T_anchor_link = self.fixed_offsets[link]
            pos, quat = self.link_pose(anchor)
            R = quat_to_matrix(quat)
            return pos + R @ T_anchor_link[:3, 3], matrix_to_quat(R @ T_anchor_link[:3, :3])
        if link not in self.link_index:
            raise BadInput("robot has no link %r" % link)
        index = self.link_index[link]
        if index < 0:
            pos, quat = self.p.getBasePositionAndOrientation(self.robot,
                                                             physicsClientId=self.client)
        else:
            state = self.p.getLinkState(self.robot, index, computeForwardKinematics=True,
                                        physicsClientId=self.client)
            pos, quat = state[4], state[5]
        return np.array(pos), np.array(quat)

    def object_pose(self, name: str) -> Tuple[np.ndarray, np.ndarray]:
        """World pose of a scene object: position (m) and quaternion (x y z w)."""
        if name not in self.object_ids:
            raise BadInput("scene has no object %r" % name)
        pos, quat = self.p.getBasePositionAndOrientation(self.object_ids[name],
                                                         physicsClientId=self.client)
        return np.array(pos), np.array(quat)

    # -------------------------------------------------------------------------- geometry
    def closest(self, names: Optional[Sequence[str]] = None,
                query_m: Optional[float] = None) -> Dict[str, Tuple[float, str]]:
        """Per object: (smallest robot-object distance (m, < 0 penetrating), robot link).

        Objects farther than ``query_m`` (default params.clearance_query_m) report
        ``(query_m, "")``.
        """
        query = self.params.clearance_query_m if query_m is None else float(query_m)
        out = {}
        for name in (names if names is not None else list(self.object_ids)):
            body = self.object_ids[name]
            best, link = query, ""
            for pt in self.p.getClosestPoints(self.robot, body, distance=query,
                                              physicsClientId=self.client):
                if pt[8] < best:
                    best, link = float(pt[8]), self.link_name.get(pt[3], str(pt[3]))
            out[name] = (best, link)
        return out

    def contacts(self, names: Optional[Sequence[str]] = None,
                 margin_m: float = 0.0) -> List[Contact]:
        """Robot-link/object pairs whose distance is <= ``margin_m`` (m); deepest first."""
        out = []
        for name in (names if names is not None else list(self.object_ids)):
            body = self.object_ids[name]
            for pt in self.p.getClosestPoints(self.robot, body, distance=margin_m,
                                              physicsClientId=self.client):
                if pt[8] <= margin_m:
                    out.append(Contact(object=name, link=self.link_name.get(pt[3], str(pt[3])),
                                       distance_m=float(pt[8]), position_on_robot=tuple(pt[5]),
                                       position_on_object=tuple(pt[6])))
        return sorted(out, key=lambda c: c.distance_m)

    def link_unit(self, index: int) -> str:
        """The rigid unit of a pybullet link: a hand (its fingers, palm and wrist link
        arm_<side>_7_link, which touch by construction) or the link itself."""
        unit = self._units.get(index)
        return unit if unit is not None else self._unit_of(index)

    def _unit_of(self, index: int) -> str:
        name = self.link_name.get(index, str(index))
        for side in ("left", "right"):
            if name.startswith("hand_%s_" % side) or name == "arm_%s_7_link" % side:
                return "hand_" + side
        return name

    def adjacent(self, a: int, b: int) -> bool:
        """True when links ``a`` and ``b`` are the same rigid unit or parent and child."""
        ua, ub = self.link_unit(a), self.link_unit(b)
        if ua == ub:
            return True
        pa, pb = self.link_parent.get(a, -2), self.link_parent.get(b, -2)
        return (pa >= -1 and self.link_unit(pa) == ub) or (pb >= -1 and self.link_unit(pb) == ua)

    def self_contacts(self) -> List[Contact]:
        """Contacts (distance < 0) between non-adjacent robot links (pybullet on the URDF
        collision meshes, convex hulls), excluding the pairs already touching at the start
        posture; ``object`` and ``link`` are the two link names, deepest first."""
        p, c = self.p, self.client
        p.performCollisionDetection(physicsClientId=c)
        out = []
        seen = set()
        for pt in p.getContactPoints(self.robot, self.robot, physicsClientId=c):
            if pt[8] >= 0.0 or self.adjacent(pt[3], pt[4]):
                continue
            a, b = sorted((self.link_name.get(pt[3], str(pt[3])),
                           self.link_name.get(pt[4], str(pt[4]))))
            if (a, b) in self.self_contact_excluded:
                continue
            key = (a, b, round(float(pt[8]), 5))
            if key in seen:
                continue
            seen.add(key)
            out.append(Contact(object=a, link=b, distance_m=float(pt[8]),
                               position_on_robot=tuple(pt[5]), position_on_object=tuple(pt[6])))
        return sorted(out, key=lambda x: x.distance_m)

    def _mesh_model(self) -> Any:
        """pinocchio's collision model of the robot (coal BVH of each URDF collision mesh, NOT
        convexified), built on first use: (model, data, geometry, geometry data, link -> the
        geometry indices of that pybullet link and the fixed links merged into it)."""
        if getattr(self, "_mesh", None) is None:
            import pinocchio as pin

            urdf = _urdf_file(self.scene.robot.model)
            with stdout_silenced():
                model = pin.buildModelFromUrdf(urdf)
                geom = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION)
            by_joint: Dict[int, List[int]] = {}
            for k, g in enumerate(geom.geometryObjects):
                by_joint.setdefault(int(g.parentJoint), []).append(k)
            link_geoms: Dict[str, List[int]] = {}
            for name, j in self.link_index.items():
                if j < 0:
                    jid = 0
                else:
                    jname = self.p.getJointInfo(self.robot, j, physicsClientId=self.client)[1]
                    jid = int(model.getJointId(jname.decode()))
                    if jid >= model.njoints:  # a fixed joint pybullet kept: no pinocchio joint
                        continue
                link_geoms[name] = by_joint.get(jid, [])
            self._mesh = (model, model.createData(), geom, pin.GeometryData(geom), link_geoms)
        return self._mesh

    def mesh_distance(self, a: str, b: str) -> Optional[float]:
        """Smallest distance (m; <= 0 when they intersect) between the TRUE collision meshes
        of robot links ``a`` and ``b`` (URDF meshes as coal BVHs, not pybullet's convex hulls)
        at the current joint positions; None when a link has no collision mesh here."""
        import coal
        import pinocchio as pin

        model, data, geom, gdata, link_geoms = self._mesh_model()
        ga, gb = link_geoms.get(a), link_geoms.get(b)
        if not ga or not gb:
            return None
        q = pin.neutral(model)
        for name, value in self.positions.items():
            if not model.existJointName(name):
                continue
            joint = model.joints[model.getJointId(name)]
            if joint.nq == 1:
                q[joint.idx_q] = value
            elif joint.nq == 2:  # continuous: cos, sin
                q[joint.idx_q:joint.idx_q + 2] = (math.cos(value), math.sin(value))
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, geom, gdata)
        best = math.inf
        for i in ga:
            Ti = coal.Transform3s(gdata.oMg[i].rotation, gdata.oMg[i].translation)
            for k in gb:
                Tk = coal.Transform3s(gdata.oMg[k].rotation, gdata.oMg[k].translation)
                gi, gk = geom.geometryObjects[i].geometry, geom.geometryObjects[k].geometry
                if coal.collide(gi, Ti, gk, Tk, coal.CollisionRequest(),
                                coal.CollisionResult()):
                    return 0.0
                res = coal.DistanceResult()
                best = min(best, float(coal.distance(gi, Ti, gk, Tk, coal.DistanceRequest(),
                                                     res)))
        return best

    def point_clearance(self, point: Sequence[float], names: Sequence[str],
                        query_m: float) -> float:
        """Smallest distance (m) from a world point to the objects ``names`` (capped at
        ``query_m``)."""
        p, c = self.p, self.client
        p.resetBasePositionAndOrientation(self.probe, [float(v) for v in point], [0, 0, 0, 1],
                                          physicsClientId=c)
        best = float(query_m)
        for name in names:
            for pt in p.getClosestPoints(self.probe, self.object_ids[name], distance=query_m,
                                         physicsClientId=c):
                best = min(best, float(pt[8]))
        return best

    def joint_state(self) -> Tuple[List[str], List[float]]:
        """Names and positions (rad or m) of every movable joint, in URDF order."""
        names = sorted(self.joints, key=lambda n: self.joints[n].index)
        return names, [self.positions[n] for n in names]
