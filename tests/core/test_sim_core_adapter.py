"""sim/evaluation/core_adapter.py: the own safety distance of an obstacle id, further candidates
included."""

from safe_teleop import controller as ctl
from safe_teleop.sim.evaluation.core_adapter import own_d_safety


def test_a_further_candidate_gets_its_objects_own_safety_distance():
    table = {"thermos": 0.05, "support_surface": 0.01, "mug#3": 0.02}
    assert own_d_safety(table, "thermos") == 0.05
    # the second and third segments grounded for "thermos" are the thermos too
    assert own_d_safety(table, "thermos#2") == 0.05
    assert own_d_safety(table, "thermos#12") == 0.05
    # a key of its own wins over its name's
    assert own_d_safety(table, "mug#3") == 0.02
    assert own_d_safety(table, "mug") is None and own_d_safety(table, "mug#2") is None
    # not a candidate key: no own d_s (the controller's default)
    for key in ("ketchup", "thermos#", "thermos#x", "#2", "thermos2"):
        assert own_d_safety(table, key) is None, key


def test_the_bridge_tables_support_ids_keep_their_own_distance():
    table = ctl.obstacle_d_safety()
    assert table.get("support_surface") == 0.01  # config/bridge.yaml
    assert own_d_safety(table, "support_surface") == 0.01
    assert own_d_safety(table, "support_surface#2") == 0.01
