"""doctor --live's pure checks: needed links, name checks, pair patterns against capsules."""

import yaml

from safe_teleop import capsules, live_check

CONFIG = live_check.CONFIG


def test_shipped_pairs_match_the_shipped_capsules():
    caps = capsules.load_capsules(CONFIG / "capsules.yaml")
    data = yaml.safe_load((CONFIG / "collision_pairs.yaml").read_text())
    got = live_check.check_pairs(caps, data["pairs"], data.get("exclude") or [])
    assert got["ok"] and got["patterns_matching_nothing"] == []
    # hands vs other arm (2 x 4 each side) + hand-hand + forearms/wrists are in; same link never
    assert got["pairs"] > 30
    assert "hand_left_safety_box" not in got["capsules_in_no_pair"]


def test_hand_patterns_match_nothing_on_gripper_capsule_names():
    caps = [dict(c, name=c["name"].replace("hand_", "gripper_"),
                 link=c["link"].replace("hand_", "gripper_"))
            for c in capsules.load_capsules(CONFIG / "capsules.yaml")]
    data = yaml.safe_load((CONFIG / "collision_pairs.yaml").read_text())
    got = live_check.check_pairs(caps, data["pairs"], [])
    assert not got["ok"]
    # the shipped list is generated (explicit capsule names): the hand names match nothing
    assert "hand_left_safety_box" in got["patterns_matching_nothing"]
    assert "gripper_left_safety_box" in got["capsules_in_no_pair"]


def test_exclude_removes_pairs_in_either_order():
    caps = [{"name": "a", "link": "la"}, {"name": "b", "link": "lb"}, {"name": "c", "link": "la"}]
    assert live_check.check_pairs(caps, [["a", "b"]], [])["pairs"] == 1
    assert live_check.check_pairs(caps, [["a", "b"]], [["b", "a"]])["pairs"] == 0
    assert live_check.check_pairs(caps, [["a", "c"]], [])["pairs"] == 0  # same link


def test_needed_links_and_profiles():
    hey5, pal = live_check.default_profile("hey5"), live_check.default_profile("pal-gripper")
    assert hey5["ee_links"]["left"] == "hand_left_grasping_frame"
    assert pal["ee_links"]["left"] == "gripper_left_grasping_frame"
    assert live_check.controller_joints(hey5)["torso_controller"] == ["torso_lift_joint"]
    links = live_check.needed_links(hey5, hey5["ee_links"], [{"link": "arm_left_1_link"}])
    assert links == ["arm_left_1_link", "base_footprint", "hand_left_grasping_frame",
                     "hand_right_grasping_frame"]
    assert live_check.check_names(["a", "b"], ["a"]) == {"ok": False, "needed": 2,
                                                         "missing": ["b"]}
