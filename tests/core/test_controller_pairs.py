"""The generated self-collision pair list (``safe-teleop generate-pairs``), the default.

The committed config/collision_pairs.yaml must be what the command makes now (same seed:
deterministic), and it must cover what the hand-written list missed: the upper arm links
arm_*_1/2 and arm_*_3 against more than the other hand, and arm_*_2_link against the torso lift
core (the twin measured that contact). Pairs are dropped only when they cannot matter: same,
rigid or adjacent links, never within d_i in the samples, or two-joint pairs whose hulls are
certified apart (pair_clearance).
"""

from pathlib import Path

import numpy as np
import pytest

from safe_teleop import controller as C
from safe_teleop.errors import BadInput

GENERATED = C.PAIRS_YAML  # the default list is the generated one


@pytest.fixture(scope="module")
def generated():
    return C.generate_self_pairs(samples=3000, seed=0, always=0.95)


def test_committed_file_is_what_the_command_makes(generated, tmp_path):
    out = tmp_path / "pairs.yaml"
    C.write_pairs_yaml(out, generated, "x")
    fresh, _ = C.load_pair_patterns(out)
    committed, exclude = C.load_pair_patterns(GENERATED)
    assert exclude == []
    assert committed == fresh


def test_generated_pairs_cover_the_upper_arms_and_drop_adjacent_links(generated):
    pairs = {frozenset(p) for p in generated["pairs"]}
    names = {n for p in pairs for n in p}
    for side in ("left", "right"):
        assert "arm_%s_1_link" % side in names and "arm_%s_2_link" % side in names
        partners = {n for p in pairs if "arm_%s_3_link" % side in p for n in p} - {
            "arm_%s_3_link" % side}
        assert len(partners) > 1  # more than the other hand
        # adjacent links (one moving joint between them) are never paired
        assert frozenset(("arm_%s_3_link" % side, "arm_%s_4_link" % side)) not in pairs
        assert frozenset(("arm_%s_5_link" % side, "arm_%s_6_link" % side)) not in pairs
    assert generated["counts"]["kept"] == len(generated["pairs"])
    # the controller accepts the file
    ctl = C.make_controller(pairs_path=Path(GENERATED))
    assert len(ctl.self_pairs()) == len(generated["pairs"])


def test_shoulder_pairs_kept_or_certified(generated):
    pairs = {frozenset(p) for p in generated["pairs"]}
    for side, housing in (("left", "torso_lift_link_1"), ("right", "torso_lift_link_2")):
        arm2 = "arm_%s_2_link" % side
        # the torso core (6 capsules, element 0): arm_2 reaches its convex hull but its mesh
        # (a column under a wide plate) is certified apart over both shoulder joints (grid
        # minimum 10.2 mm, bound 5.5 mm at 2 deg), so no piece is a pair
        core = [n for n in ("torso_lift_link_0_p%d" % k for k in range(6))]
        assert not any(frozenset((arm2, c)) in pairs for c in core), side
        cert = generated["certified"]["arm_%s_2_link_0|torso_lift_link_0" % side]
        assert cert["geometry"] == "mesh" and cert["certified_min_m"] > 0.0
        # the shoulder housing it is mounted next to: hulls certified >= 5 mm apart over both
        # joint ranges (measured grid minimum 18.6 mm), so the pair is dropped
        assert frozenset((arm2, housing)) not in pairs
        cert = generated["certified"]["arm_%s_2_link_0|torso_lift_link_%s" % (
            side, housing.rsplit("_", 1)[1])]
        assert cert["certified_min_m"] > 0.005
        assert cert["grid_min_m"] - cert["bound_m"] == pytest.approx(cert["certified_min_m"])
    assert generated["counts"]["two_joint_never_touch"] > 0


def test_no_pair_inside_d_s_at_the_start_postures():
    """No generated pair is closer than d_s where the robot starts (nominal posture, the
    scenes' start posture): a pair there would be relaxed and hold the arm at rest."""
    import yaml

    ctl = C.make_controller(C.load_params(use_head=True))
    core = C._core()
    d_s = float(ctl.params.d_safety_m)
    names = list(ctl.joint_names())
    postures = [C.nominal_q(ctl)]
    for scene in ("pick_place_000", "pick_place_003"):
        joints = yaml.safe_load((C.CONFIG_DIR.parent / "scenes" / ("%s.yaml" % scene))
                                .read_text())["robot"]["joints"]
        q = C.nominal_q(ctl).copy()
        for name, value in joints.items():
            if name in names:
                q[names.index(name)] = value
        postures.append(q)
    for q in postures:
        caps = {c["name"]: c for c in ctl.capsules_at(q)}
        for a, b in ctl.self_pairs():
            A, B = caps[a], caps[b]
            d = core.capsule_capsule_distance(A["a"], A["b"], A["radius"], B["a"], B["b"],
                                              B["radius"])["distance"]
            assert d > d_s, (a, b, d)


def test_two_joint_certificate_on_known_geometry():
    """The bound holds: the certified minimum never exceeds a finer grid's minimum."""
    from safe_teleop import capsules, pair_clearance, robot_model

    text = robot_model.urdf_text(uri_style="path")
    meshes = capsules.collision_meshes(text)
    ctl = C.make_controller()
    coarse = pair_clearance.two_joint_clearance(ctl, text, "arm_left_2_link",
                                                meshes["arm_left_2_link"], "torso_lift_link",
                                                [meshes["torso_lift_link"][1]],
                                                step_rad=np.radians(6.0))
    fine = pair_clearance.two_joint_clearance(ctl, text, "arm_left_2_link",
                                              meshes["arm_left_2_link"], "torso_lift_link",
                                              [meshes["torso_lift_link"][1]],
                                              step_rad=np.radians(1.5))
    assert coarse["certified_min_m"] <= fine["grid_min_m"]
    assert fine["certified_min_m"] <= fine["grid_min_m"] <= coarse["grid_min_m"]
    # three moving joints between the links: no certificate
    assert pair_clearance.two_joint_clearance(ctl, text, "arm_left_3_link",
                                              meshes["arm_left_3_link"], "torso_lift_link",
                                              meshes["torso_lift_link"]) is None


@pytest.mark.slow
def test_generate_pairs_on_a_robot_with_other_link_names(tmp_path):
    """Robot independence: the pairs are made of the capsules of the URDF given, so a robot
    whose hand links are named otherwise (here the TIAGo++ with hand_* renamed gripper_*, as a
    PAL-gripper URDF names them) gets pairs on its own names, none of the shipped Hey5 names."""
    import json
    import subprocess
    import sys

    from safe_teleop import robot_model

    urdf = tmp_path / "renamed.urdf"
    urdf.write_text(robot_model.resolve_uris(robot_model.urdf_text(uri_style="path"), "path")
                    .replace("hand_", "gripper_"))
    caps = tmp_path / "caps.yaml"
    pairs = tmp_path / "pairs.yaml"
    cli = [sys.executable, "-m", "safe_teleop.cli"]
    subprocess.run(cli + ["fit-capsules", "--urdf", str(urdf), "--out", str(caps), "--cache",
                          str(tmp_path / "cache")], check=True, capture_output=True)
    out = json.loads(subprocess.run(
        cli + ["generate-pairs", "--samples", "60", "--urdf", str(urdf), "--capsules", str(caps),
               "--ee-links", "gripper_left_grasping_frame", "gripper_right_grasping_frame",
               "--out", str(pairs), "--json"], check=True, capture_output=True, text=True).stdout)
    got, _ = C.load_pair_patterns(pairs)
    names = {n for p in got for n in p}
    assert out["kept"] == len(got) > 100
    assert {"gripper_left_safety_box", "gripper_right_safety_box"} <= names
    assert not any(n.startswith("hand_") for n in names)
    # the fingers of the renamed hand are still left out (DEFAULT_EXCLUDE has no hand_ prefix)
    assert not any("thumb" in n or "index" in n for n in names)
    # a missing end-effector link is a clear error
    proc = subprocess.run(cli + ["generate-pairs", "--samples", "5", "--urdf", str(urdf),
                                 "--capsules", str(caps)], capture_output=True, text=True)
    assert proc.returncode == 2 and "hand_left_grasping_frame" in proc.stderr


def test_mesh_certificate_is_never_weaker_than_the_hull_one():
    """arm_2 beside the torso lift core (a column under a wide plate): its convex hull fills the
    space under the plate that the mesh leaves empty, so the hulls touch over the two shoulder
    joints while the meshes provably stay apart; the mesh distance is never below the hull's."""
    from safe_teleop import capsules, pair_clearance, robot_model

    text = robot_model.urdf_text(uri_style="path")
    meshes = capsules.collision_meshes(text)
    ctl = C.make_controller()
    core = [meshes["torso_lift_link"][0]]
    out = {g: pair_clearance.two_joint_clearance(ctl, text, "arm_left_2_link",
                                                 meshes["arm_left_2_link"], "torso_lift_link",
                                                 core, geometry=g)
           for g in ("hull", "mesh")}
    assert out["mesh"]["grid_min_m"] >= out["hull"]["grid_min_m"]
    assert out["hull"]["certified_min_m"] <= 0.0 < out["mesh"]["certified_min_m"]
    with pytest.raises(BadInput):
        pair_clearance.two_joint_clearance(ctl, text, "arm_left_2_link", meshes["arm_left_2_link"],
                                           "torso_lift_link", core, geometry="sphere")
