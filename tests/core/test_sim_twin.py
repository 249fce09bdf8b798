"""The pybullet twin: scene files, kinematics against pinocchio, camera, contacts."""

import math
from pathlib import Path

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.rotations import pose_matrix
from safe_teleop.rotations import to_matrix as quat_to_matrix
from safe_teleop.sim.scenes.scene import (
    Reference,
    load_scene,
    parse_scene,
    reference_at,
    save_scene,
)
from safe_teleop.sim.twin.camera import Camera, CameraParams, depth_to_cloud
from safe_teleop.sim.twin.ik_baseline import DLSBaseline, PinocchioKinematics, base_matrix
from safe_teleop.sim.twin.robot import Twin

SCENES = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/scenes"

SCENE = {
    "robot": {"model": "tiago_dual", "base": [0.1, -0.05, 0.2],
              "joints": {"torso_lift_joint": 0.25, "head_2_joint": -0.7, "head_1_joint": 0.2}},
    "objects": [
        {"name": "table", "shape": "box", "size": [0.6, 1.0, 0.74],
         "pose": [0.95, 0.1, 0.37, 0, 0, 0, 1], "color": [0.6, 0.4, 0.2, 1]},
        {"name": "ketchup", "description": "red sauce bottle", "shape": "cylinder",
         "size": [0.03, 0.2], "pose": [0.8, 0.25, 0.84, 0, 0, 0, 1], "color": [0.8, 0.1, 0.1, 1]},
        {"name": "ball", "shape": "sphere", "size": [0.05],
         "pose": [0.78, 0.0, 0.79, 0, 0, 0, 1], "color": [0.1, 0.8, 0.1, 1]},
        {"name": "crate", "shape": "box", "size": [0.08, 0.12, 0.1],
         "pose": [0.85, -0.15, 0.79, 0, 0, 0.3826834, 0.9238795], "color": [0.9, 0.8, 0.1, 1]},
    ],
    "speech": [{"t": 0.5, "text": "avoid the red sauce"}],
    "operator": {"rate_hz": 50, "right": [
        {"t": 0.0, "pose": [0.5, -0.3, 0.9, 0, 0, 0, 1], "engaged": True, "gripper": "open"},
        {"t": 1.0, "pose": [0.7, -0.3, 1.0, 0, 0, 0, 1], "engaged": True, "gripper": "closed"}]},
}


@pytest.fixture(scope="module")
def scene():
    return parse_scene(SCENE, source="test.yaml")


@pytest.fixture(scope="module")
def twin(scene):
    with Twin(scene) as tw:
        yield tw


def test_scene_parses_and_round_trips(scene, tmp_path):
    assert [o.name for o in scene.objects] == ["table", "ketchup", "ball", "crate"]
    assert scene.object("ketchup").description == "red sauce bottle"
    assert scene.speech[0].text == "avoid the red sauce"
    assert scene.operator.duration() == pytest.approx(1.0)
    path = save_scene(scene, tmp_path / "s.yaml")
    again = load_scene(path)
    assert [o.name for o in again.objects] == [o.name for o in scene.objects]
    assert again.objects[3].pose == pytest.approx(scene.objects[3].pose, abs=1e-4)
    assert again.operator.right[1].gripper == "closed"


def test_reference_interpolates(scene):
    ref = reference_at(scene.operator.right, 0.5)
    assert ref.position == pytest.approx([0.6, -0.3, 0.95])
    assert ref.linear_velocity == pytest.approx([0.2, 0.0, 0.1])
    assert reference_at(scene.operator.right, 5.0).gripper == "closed"
    assert reference_at(scene.operator.left, 0.5) is None


def _bad(path, value):
    import copy

    data = copy.deepcopy(SCENE)
    node = data
    keys = path.split(".")
    for key in keys[:-1]:
        node = node[int(key)] if key.isdigit() else node[key]
    last = keys[-1]
    if value is KeyError:
        del node[last]
    else:
        node[int(last) if last.isdigit() else last] = value
    return data


@pytest.mark.parametrize("path,value,message", [
    ("objects.1.pose", [0, 0, 0, 0, 0, 1], r"objects\[1\]\.pose: expected 7 numbers, got 6"),
    ("objects.1.pose", [0, 0, 0, 0, 0, 0, 0], r"objects\[1\]\.pose: quaternion"),
    ("objects.2.size", [float("nan")], r"objects\[2\]\.size\[0\]: must be finite"),
    ("objects.0.shape", "cone", r"objects\[0\]\.shape: must be one of"),
    ("objects.3.size", [0.1, -0.1, 0.1], r"objects\[3\]\.size\[1\]: must be > 0"),
    ("objects.3.color", [2, 0, 0, 1], r"objects\[3\]\.color"),
    ("objects.2.name", "table", r"objects\[2\]\.name: duplicate"),
    ("objects.1.radius", 3, r"objects\[1\]: unknown field\(s\) radius"),
    ("robot.base", [0, 0], r"robot\.base: expected 3 numbers"),
    ("robot.joints", {"arm_left_1_joint": "x"}, r"robot\.joints\.arm_left_1_joint"),
    ("robot", KeyError, r"robot: missing"),
    ("speech.0", {"t": 1.0}, r"speech\[0\]: give exactly one of text or wav"),
    ("operator.right.1.t", 0.0, r"operator\.right\[1\]\.t: times must increase"),
    ("operator.right.0.gripper", "half", r"operator\.right\[0\]\.gripper"),
    ("operator.right.0.engaged", "yes", r"operator\.right\[0\]\.engaged"),
])
def test_bad_scene_names_the_field(path, value, message):
    with pytest.raises(BadInput, match="test.yaml: " + message):
        parse_scene(_bad(path, value), source="test.yaml")


def test_bad_scene_files(tmp_path):
    with pytest.raises(BadInput, match="not found"):
        load_scene(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: [unclosed\n")
    with pytest.raises(BadInput, match="not valid YAML"):
        load_scene(bad)
    bad.write_text("- just a list\n")
    with pytest.raises(BadInput, match="must be a YAML mapping"):
        load_scene(bad)
    with pytest.raises(BadInput, match="mesh: file not found"):
        parse_scene({"robot": {}, "objects": [{"name": "m", "shape": "mesh", "mesh": "no.obj",
                                               "pose": [0, 0, 0, 0, 0, 0, 1]}]}, "x.yaml")


def test_unknown_joint_in_scene_is_bad_input():
    with pytest.raises(BadInput, match="unknown joint"):
        Twin(parse_scene({"robot": {"joints": {"elbow_of_nobody": 0.1}}}))


def test_twin_links_match_pinocchio_fk(scene, twin):
    kin = PinocchioKinematics()
    T_world_base = base_matrix(scene.robot.base)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = {n: rng.uniform(j.lower, j.upper) for n, j in twin.joints.items()
             if n.startswith(("arm_", "torso", "head_"))}
        twin.set_joint_positions(q)
        kin.set_positions(q)
        for frame in ("arm_left_tool_link", "arm_right_tool_link", "hand_left_grasping_frame",
                      "xtion_rgb_optical_frame", "arm_right_4_link"):
            pos, quat = twin.link_pose(frame)
            T = kin.frame_pose(frame, T_world_base)
            assert np.abs(pos - T[:3, 3]).max() < 1e-6, frame
            assert np.abs(quat_to_matrix(quat) - T[:3, :3]).max() < 1e-5, frame
    twin.set_joint_positions(scene.robot.joints)


def _surface_distance(obj, points_world):
    """Unsigned distance (m) of world points to the surface of a box/cylinder/sphere."""
    T = pose_matrix(obj.pose[:3], obj.pose[3:])
    local = (points_world - T[:3, 3]) @ T[:3, :3]
    if obj.shape == "sphere":
        return np.abs(np.linalg.norm(local, axis=1) - obj.size[0])
    if obj.shape == "box":
        half = np.array(obj.size) / 2.0
        q = np.abs(local) - half
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return np.abs(outside + inside)
    radius, height = obj.size
    dr = np.linalg.norm(local[:, :2], axis=1) - radius
    dz = np.abs(local[:, 2]) - height / 2.0
    q = np.stack([dr, dz], axis=1)
    return np.abs(np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0))


def test_camera_cloud_lies_on_the_rendered_objects(scene, twin):
    twin.set_joint_positions(scene.robot.joints)
    camera = Camera(twin, CameraParams(width=160, height=120))
    frame = camera.render()
    assert frame.rgb.shape == (120, 160, 3) and frame.cloud.shape == (120, 160, 3)
    seen = 0
    for name, body in twin.object_ids.items():
        mask = frame.segmentation == body
        if mask.sum() < 20:
            continue
        seen += 1
        pts = frame.cloud[mask].astype(float)
        world = pts @ frame.T_world_camera[:3, :3].T + frame.T_world_camera[:3, 3]
        dist = _surface_distance(scene.object(name), world)
        assert np.percentile(dist, 99) < 0.01, (name, np.percentile(dist, 99))
        # the segment's colour is the object's colour (lit, so only roughly)
        mean = frame.rgb[mask].mean(axis=0) / 255.0
        assert np.argmax(mean) == np.argmax(scene.object(name).color[:3]) or name == "table"
    assert seen >= 3
    # organized and registered: each point projects back onto its own pixel
    v, u = np.nonzero(np.isfinite(frame.depth_m))
    pts = frame.cloud[v, u].astype(float)
    proj = pts @ frame.K.T
    assert np.abs(proj[:, 0] / proj[:, 2] - u).max() < 1e-3
    assert np.abs(proj[:, 1] / proj[:, 2] - v).max() < 1e-3
    assert np.all(np.isnan(frame.cloud[frame.segmentation == -1]))


def test_depth_to_cloud_pinhole():
    K = np.array([[100.0, 0, 1.5], [0, 100.0, 0.5], [0, 0, 1]])
    cloud = depth_to_cloud(np.full((2, 4), 2.0), K)
    assert cloud[0, 0] == pytest.approx([-0.03, -0.01, 2.0])
    assert cloud[1, 3] == pytest.approx([0.03, 0.01, 2.0])


def test_camera_params_are_validated(twin):
    with pytest.raises(BadInput, match="hfov"):
        CameraParams(hfov_deg=0.0).validate()
    with pytest.raises(BadInput, match="not a robot link"):
        Camera(twin, CameraParams(frame="no_such_frame"))
    assert CameraParams(width=640, height=480).fx == pytest.approx(577.0, abs=5.0)


def test_link_culling_renders_the_same_frame(twin):
    """Hiding the robot links outside the frustum changes no pixel of RGB, depth or labels, and
    the links are visible again afterwards (an unculled render after a culled one is equal)."""
    plain = Camera(twin, CameraParams(cull_links=False))
    culled = Camera(twin, CameraParams(cull_links=True))
    rng = np.random.default_rng(3)
    start = dict(twin.positions)
    hidden_counts = []
    try:
        for k in range(3):
            if k:
                twin.set_joint_positions({
                    n: float(rng.uniform(max(j.lower, -2.0), min(j.upper, 2.0)))
                    for n, j in twin.joints.items() if n.startswith(("arm_", "head_"))})
            hidden_counts.append(len(culled.culler.outside(culled.pose())))
            a, b, again = plain.render(), culled.render(), plain.render()
            assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.rgb, again.rgb)
            assert np.array_equal(a.segmentation, b.segmentation)
            assert np.array_equal(np.isnan(a.depth_m), np.isnan(b.depth_m))
            assert np.array_equal(np.nan_to_num(a.depth_m), np.nan_to_num(b.depth_m))
    finally:
        twin.set_joint_positions(start)
    assert max(hidden_counts) > 0  # something was culled
    with pytest.raises(BadInput, match="cull_margin_m"):
        CameraParams(cull_margin_m=-1.0).validate()
    with pytest.raises(BadInput, match="cull_links"):
        CameraParams(cull_links="yes").validate()


def test_hand_pushed_into_a_box_reports_contact():
    q = {"torso_lift_joint": 0.2, "arm_right_1_joint": 0.2, "arm_right_2_joint": -0.3,
         "arm_right_4_joint": 1.6}
    with Twin(parse_scene({"robot": {"joints": q}})) as probe:
        hand, _ = probe.link_pose("hand_right_grasping_frame")
    box_far = {"name": "box", "shape": "box", "size": [0.1, 0.1, 0.1],
               "pose": [float(hand[0]) + 0.25, float(hand[1]), float(hand[2]), 0, 0, 0, 1]}
    with Twin(parse_scene({"robot": {"joints": q}, "objects": [box_far]})) as tw:
        assert tw.contacts() == []
        clearance, _ = tw.closest()["box"]
        assert 0.0 < clearance < 0.3
        # push the hand into the box: DLS IK drives the grasping frame to the box centre
        kin = PinocchioKinematics()
        limits = {n: (j.lower, j.upper, j.velocity) for n, j in tw.joints.items()}
        ik = DLSBaseline(kin, (0.0, 0.0, 0.0), {"right": "hand_right_grasping_frame"}, limits)
        target = Reference(np.array(box_far["pose"][:3]), np.array(tw.link_pose(
            "hand_right_grasping_frame")[1]), True, "open", np.zeros(3))
        contacts = []
        for _ in range(100):
            tw.command_joints(ik.step(dict(tw.positions), {"right": target}, tw.dt))
            tw.step()
            contacts = tw.contacts()
            if contacts:
                break
        assert contacts, "the hand never touched the box"
        assert contacts[0].object == "box"
        assert contacts[0].link.startswith(("hand_right", "arm_right", "wrist_right"))
        assert contacts[0].distance_m <= 0.0


def test_commands_are_checked_and_velocity_limited(twin):
    start = twin.positions["arm_left_1_joint"]
    with pytest.raises(BadInput, match="finite"):
        twin.command_joints({"arm_left_1_joint": float("nan")})
    assert twin.command_joints({"no_such_joint": 1.0}) == ["no_such_joint"]
    twin.command_joints({"arm_left_1_joint": start + 1.0})
    twin.step()
    vmax = twin.joints["arm_left_1_joint"].velocity
    assert twin.positions["arm_left_1_joint"] == pytest.approx(start + vmax * twin.dt)
    with pytest.raises(BadInput):
        twin.command_base_twist(float("inf"), 0, 0)
    x0 = twin.base.copy()
    twin.command_base_twist(0.5, 0.0, 0.0)
    twin.step()
    twin.command_base_twist(0.0, 0.0, 0.0)
    yaw = x0[2]
    assert twin.base[:2] == pytest.approx(x0[:2] + 0.5 * twin.dt * np.array([math.cos(yaw),
                                                                              math.sin(yaw)]))
    twin.set_base(x0)
    twin.set_joint_positions({"arm_left_1_joint": start})
    twin.command_joints({"arm_left_1_joint": start})


def test_closing_hand_carries_the_object_and_opening_releases_it():
    q = {"torso_lift_joint": 0.2, "arm_right_1_joint": 0.2, "arm_right_2_joint": -0.3,
         "arm_right_4_joint": 1.6}
    with Twin(parse_scene({"robot": {"joints": q}})) as probe:
        hand, _ = probe.link_pose("hand_right_grasping_frame")
    ball = {"name": "ball", "shape": "sphere", "size": [0.03],
            "pose": [float(hand[0]), float(hand[1]), float(hand[2]), 0, 0, 0, 1]}
    far = {"name": "far", "shape": "sphere", "size": [0.03],
           "pose": [float(hand[0]) + 0.5, float(hand[1]), float(hand[2]), 0, 0, 0, 1]}
    with Twin(parse_scene({"robot": {"joints": q}, "objects": [ball, far]})) as tw:
        tw.set_gripper("right", 1.0)
        assert tw.held["right"][0] == "ball"
        tw.command_joints({"arm_right_1_joint": 0.5})
        for _ in range(30):
            tw.step()
        moved, _ = tw.object_pose("ball")
        hand_now, _ = tw.link_pose("hand_right_grasping_frame")
        assert np.linalg.norm(moved - hand) > 0.05
        assert np.linalg.norm(moved - hand_now) < 1e-6
        tw.set_gripper("right", 0.0)
        assert "right" not in tw.held
        tw.command_joints({"arm_right_1_joint": 0.2})
        for _ in range(30):
            tw.step()
        assert np.linalg.norm(tw.object_pose("ball")[0] - moved) < 1e-9  # stays where released
        assert np.linalg.norm(tw.object_pose("far")[0] - np.array(far["pose"][:3])) < 1e-9


def test_hands_driven_together_report_a_self_contact():
    """Self-contacts: two non-adjacent links (here the two hands) penetrating; none at start,
    none between a hand's own fingers and palm (one rigid unit) or parent and child."""
    from pathlib import Path

    start = load_scene(Path(__file__).resolve().parents[2]
                       / "catkin_ws/src/safe_teleop/scenes/pick_place_000.yaml").robot.joints
    with Twin(parse_scene({"robot": {"joints": start}})) as tw:
        assert tw.self_contacts() == []
        assert all(a == "base_footprint" for a, _ in tw.self_contact_excluded)
        kin = PinocchioKinematics()
        limits = {n: (j.lower, j.upper, j.velocity) for n, j in tw.joints.items()}
        frames = {"left": "hand_left_grasping_frame", "right": "hand_right_grasping_frame"}
        ik = DLSBaseline(kin, (0.0, 0.0, 0.0), frames, limits)
        targets = {side: Reference(np.array([0.6, 0.0, 1.0]), np.array(tw.link_pose(
            frames[side])[1]), True, "open", np.zeros(3)) for side in frames}
        between = []
        for _ in range(300):
            tw.command_joints(ik.step(dict(tw.positions), targets, tw.dt))
            tw.step()
            between = [c for c in tw.self_contacts()
                       if {"left" in c.object, "left" in c.link} == {True, False}
                       and {"right" in c.object, "right" in c.link} == {True, False}]
            if between:
                break
        assert between, "the hands met without a self-contact"
        c = between[0]
        assert c.distance_m < 0.0 and not tw.adjacent(tw.link_index[c.object],
                                                      tw.link_index[c.link])
        # the true meshes (not the hulls) of the two links: they meet too (within 2 mm)
        mesh = tw.mesh_distance(c.object, c.link)
        assert mesh is not None and mesh <= 0.002, mesh
        from safe_teleop.sim.evaluation.metrics import RunMetrics

        metrics = RunMetrics(obstacles=[])
        metrics.record(tw, 0.0, frames, {"left": None, "right": None})
        out = metrics.summary()
        if mesh <= 0.0:
            assert out["self_collided"] and out["self_collided_hull"]
        # a contact of the hulls whose meshes stay apart is reported apart, not counted
        real = tw.mesh_distance
        tw.mesh_distance = lambda a, b: 0.004
        apart = RunMetrics(obstacles=[])
        apart.record(tw, 0.0, frames, {"left": None, "right": None})
        tw.mesh_distance = real
        out = apart.summary()
        assert not out["self_collided"] and out["self_collided_hull"]
        assert out["self_contacts_hull_only"] >= 1 and out["self_contact_depth_max_m"] == 0.0
        assert out["self_contact_hull_events"][0]["mesh_distance_m"] == 0.004
        # the hulls contain the meshes: a mesh distance is never below the hull distance
        a, b = tw.link_index["arm_right_2_link"], tw.link_index["torso_lift_link"]
        hull = min(pt[8] for pt in tw.p.getClosestPoints(tw.robot, tw.robot, 0.3, a, b,
                                                         physicsClientId=tw.client))
        assert tw.mesh_distance("arm_right_2_link", "torso_lift_link") >= hull - 1e-4
        tw.set_gripper("right", 1.0)  # closing fingers touch their own palm: not counted
        assert all("hand_right" not in x.object or "hand_right" not in x.link
                   for x in tw.self_contacts())


def test_support_surface_from_the_head_cloud(scene, twin):
    from safe_teleop.meshing.support_surface import detect_support, support_mesh

    frame = Camera(twin).render()
    cloud = frame.cloud.reshape(-1, 3).astype(float)
    world = cloud @ frame.T_world_camera[:3, :3].T + frame.T_world_camera[:3, 3]
    surface = detect_support(world, base_xy_yaw=twin.base)
    assert surface is not None and surface.normal[2] > 0.99
    assert surface.height_m == pytest.approx(0.74, abs=0.006)  # the table top (scene: 0.74 m)
    vertices, triangles = support_mesh(surface)
    top = vertices[: len(vertices) // 2]
    assert np.all(np.abs(top[:, 2] - 0.74) < 0.006) and triangles.shape[1] == 3
    # the footprint stays on the table (x 0.65..1.25, y -0.4..0.6), roughly covering what is seen
    assert top[:, 0].min() > 0.6 and top[:, 0].max() < 1.3 and top[:, 1].max() < 0.65
    # closed and outward: the signed volume of the slab is its area times its thickness
    v = vertices[triangles]
    volume = np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6.0
    assert volume > 0.0
    # the ball standing on the table is above the slab (a grasp of it is not blocked)
    ball = scene.object("ball")
    assert ball.pose[2] - ball.size[0] >= top[:, 2].max() - 0.006
    # bad input: nothing to find, NaN, wrong shape
    assert detect_support(np.zeros((0, 3))) is None
    assert detect_support(np.full((1000, 3), np.nan)) is None
    with pytest.raises(BadInput, match="N x 3"):
        detect_support(np.zeros((10, 2)))


def test_scene_fields_of_the_generator_round_trip(scene, tmp_path):
    import copy

    from safe_teleop.sim.scenes.scene import TaskSpec, scene_to_dict

    s = copy.deepcopy(scene)
    s.meta = {"seed": 3, "kind": "both_arms", "named": ["ketchup"]}
    s.task = TaskSpec(arm="right", pick="ball", place=(0.8, 0.1, 0.8),
                      also=[TaskSpec(arm="left", pick="crate", place=(0.9, -0.1, 0.8))])
    s.scripted_operator = copy.deepcopy(s.operator)
    back = load_scene(save_scene(s, tmp_path / "s.yaml"))
    assert back.meta == s.meta and back.picked() == ["ball", "crate"]
    assert [t.arm for t in back.task.all()] == ["right", "left"]
    assert scene_to_dict(back)["scripted_operator"] == scene_to_dict(s)["scripted_operator"]
    data = scene_to_dict(s)
    data["task"]["also"][0]["arm"] = "right"
    with pytest.raises(BadInput, match="task.also: each task needs its own arm"):
        parse_scene(data, source="test.yaml")
    data = scene_to_dict(s)
    data["failed"] = ""
    with pytest.raises(BadInput, match="failed"):
        parse_scene(data, source="test.yaml")


def test_support_surface_node_switches_by_voice_and_draws_a_slab():
    from safe_teleop.meshing.support_surface import SupportSurface, support_mesh
    from safe_teleop.nodes.support_surface_node import MARKER_NS, support_command, support_markers

    assert support_command([], ["table"]) is False          # "you may touch the table"
    assert support_command(["Shelf "], []) is True           # "avoid the shelf"
    assert support_command(["ketchup"], ["mug"]) is None     # not about the support surface
    square = np.array([[0.5, -0.5], [1.0, -0.5], [1.0, 0.5], [0.5, 0.5]])
    surface = SupportSurface(normal=np.array([0.0, 0.0, 1.0]), offset=-0.74, height_m=0.74,
                             footprint=square, inliers=1000)
    V, T = support_mesh(surface)
    assert len(V) == 8 and len(T) == 12
    hull, label = support_markers(V, T, "world")
    assert hull.ns == MARKER_NS and len(hull.points) == 3 * len(T) and hull.color.a < 1.0
    assert label.text == "support_surface" and label.header.frame_id == "world"
    assert all(m.action == m.DELETE for m in support_markers(V, T, "world", delete=True))
    # the shelf parts get their own marker ids and labels in the same namespace
    board, board_label = support_markers(V, T, "world", part="support_board")
    assert (board.ns, board.id, board_label.id, board_label.text) == (
        MARKER_NS, 2, 3, "support_board")
    assert support_command([], ["shelf"]) is False           # "you may touch the shelf"


def _head_cloud_world(tw):
    frame = Camera(tw).render()
    cloud = frame.cloud.reshape(-1, 3).astype(float)
    cloud = cloud[np.all(np.isfinite(cloud), axis=1)]
    return cloud @ frame.T_world_camera[:3, :3].T + frame.T_world_camera[:3, 3]


def _box_of(obj):
    c, h = np.array(obj.pose[:3]), np.array(obj.size) / 2
    return c - h, c + h


def _furniture_of(path):
    from safe_teleop.meshing.support_surface import detect_furniture, detect_support

    scene = load_scene(path)
    with Twin(scene) as tw:
        world = _head_cloud_world(tw)
        surface = detect_support(world, base_xy_yaw=tw.base)
        return scene, surface, detect_furniture(world, surface, base_xy_yaw=tw.base)


@pytest.mark.parametrize("seed", range(32))
def test_shelf_board_and_back_panel_from_the_head_cloud(seed):
    """Every committed scene: a shelf's board over the support surface and its back panel are
    found where the generator put them (shelf_top, shelf_back), the objects standing on the
    shelf are in neither; a table scene has no furniture."""
    from safe_teleop.meshing.support_surface import BACK_ID, BOARD_ID

    scene, _, parts = _furniture_of(SCENES / ("pick_place_%03d.yaml" % seed))
    if scene.meta["kind"] != "shelf":
        assert parts == {}
        return
    assert set(parts) == {BOARD_ID, BACK_ID}
    top_lo, top_hi = _box_of(scene.object("shelf_top"))
    back_lo, back_hi = _box_of(scene.object("shelf_back"))
    board = parts[BOARD_ID][0]
    # the board slab: under side at the board's (within 1 cm), from the board's front edge back
    assert board[:, 2].min() == pytest.approx(top_lo[2], abs=0.01)
    assert board[:, 2].max() >= top_hi[2] - 0.01
    assert board[:, 0].min() == pytest.approx(top_lo[0], abs=0.01)
    assert board[:, 0].max() >= back_lo[0] - 0.01
    # ... covering the hands' reach sideways (|y| <= 0.38 m + most of a hand)
    assert board[:, 1].min() < -0.40 and board[:, 1].max() > 0.40
    back = parts[BACK_ID][0]
    assert back[:, 0].min() == pytest.approx(back_lo[0], abs=0.01)  # its front face
    assert back[:, 2].min() == pytest.approx(back_lo[2], abs=0.01)  # from the shelf's top ...
    assert back[:, 2].max() >= back_hi[2] - 0.01  # ... up to the board
    # the objects standing on the shelf (a grasp or place of them) are outside both slabs
    for obj in scene.objects:
        if obj.name.startswith("shelf"):
            continue
        lo, hi = _box_of(obj) if obj.shape == "box" else (
            np.array(obj.pose[:3]) - 0.03, np.array(obj.pose[:3]) + 0.03)
        for V, _ in parts.values():
            overlap = np.all(np.minimum(hi, V.max(axis=0)) > np.maximum(lo, V.min(axis=0)))
            assert not overlap, (obj.name, V.min(axis=0), V.max(axis=0))
    # closed, outward boxes
    for V, T in parts.values():
        v = V[T]
        volume = np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6.0
        assert volume == pytest.approx(np.prod(V.max(axis=0) - V.min(axis=0)), rel=1e-6)


def test_furniture_bad_input():
    from safe_teleop.meshing.support_surface import box_mesh, detect_furniture

    _, surface, _ = _furniture_of(SCENES / "pick_place_000.yaml")
    assert detect_furniture(np.zeros((0, 3)), surface) == {}
    assert detect_furniture(np.full((500, 3), np.nan), surface) == {}
    with pytest.raises(BadInput, match="N x 3"):
        detect_furniture(np.zeros((10, 2)), surface)
    with pytest.raises(BadInput, match="hi must exceed lo"):
        box_mesh((0, 0, 0), (1, 0, 1))
