"""The mesher's held set survives a round trip through plain lists (the parameter server)."""

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.meshing.registry import Registry, entries_to_plain, meshes_from_plain
from safe_teleop.meshing.result import MeshResult

CUBE_V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * 0.1
CUBE_T = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                   [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]],
                  np.int32)[:, [0, 2, 1]]  # outward (counter-clockwise from outside)


def test_round_trip_keeps_geometry():
    reg = Registry()
    reg.put("crate", MeshResult(CUBE_V + [0.5, 0.0, 0.7], CUBE_T, {"pipeline": "fast"}))
    reg.put("mug", MeshResult(CUBE_V, CUBE_T))
    back = meshes_from_plain(entries_to_plain(reg.snapshot()))
    assert sorted(back) == ["crate", "mug"]
    np.testing.assert_allclose(back["crate"].vertices_world, CUBE_V + [0.5, 0.0, 0.7])
    np.testing.assert_array_equal(back["crate"].triangles, CUBE_T)
    assert back["crate"].volume_m3 == pytest.approx(0.001)


@pytest.mark.parametrize("bad", [
    "not a mapping",
    {"x": {"vertices": [[0, 0, 0]]}},                                   # no triangles
    {"x": {"vertices": [[float("nan"), 0, 0]] * 8, "triangles": CUBE_T.tolist()}},
    {"x": {"vertices": CUBE_V.tolist(), "triangles": (CUBE_T + 8).tolist()}},  # out of range
    {"x": {"vertices": CUBE_V.tolist()[:3], "triangles": [[0, 1, 2]]}},  # not closed
])
def test_corrupt_saved_set_is_refused(bad):
    with pytest.raises(BadInput):
        meshes_from_plain(bad)
