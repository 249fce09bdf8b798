"""The generated self-collision pair list (``safe-teleop generate-pairs``).

The committed config/collision_pairs_generated.yaml must be what the command makes now (same
seed: deterministic), and it must cover what the hand-written list misses: the upper arm links
arm_*_1/2 and arm_*_3 against more than the other hand.
"""

from pathlib import Path

import pytest

from safe_teleop import controller as C

GENERATED = C.CONFIG_DIR / "collision_pairs_generated.yaml"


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
