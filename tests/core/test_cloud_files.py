"""Point-cloud files through Open3D (safe_teleop.cloud_files), as grounding (organized PCD)
and meshing (points) read them."""

import numpy as np
import pytest

from safe_teleop.cloud_files import pcd_header, read_points
from safe_teleop.errors import BadInput
from safe_teleop.grounding.cloud_io import load_cloud, load_pcd, save_pcd
from safe_teleop.meshing.cloud_io import read_cloud

o3d = pytest.importorskip("open3d")


def _binary_pcd(path, values, size=4, width=None, height=1, fields="x y z"):
    n = len(values)
    header = ("VERSION 0.7\nFIELDS %s\nSIZE %d %d %d\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\n"
              "HEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n"
              % (fields, size, size, size, width or n, height, n))
    path.write_bytes(header.encode() + np.asarray(values, "<f%d" % size).tobytes())
    return path


def test_organized_float32_round_trip_keeps_layout_and_nans(tmp_path):
    cloud = np.arange(2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3)
    cloud[1, 2] = np.nan
    cloud[0, 1, 0] = np.inf
    save_pcd(tmp_path / "c.pcd", cloud)
    assert pcd_header(tmp_path / "c.pcd")["WIDTH"] == ["3"]
    back = load_pcd(tmp_path / "c.pcd")
    assert back.shape == (2, 3, 3) and back.dtype == np.float32
    np.testing.assert_array_equal(back, cloud)
    np.testing.assert_array_equal(load_cloud(tmp_path / "c.pcd"), cloud)


def test_float64_pcd_values_are_read(tmp_path):
    """FLOAT64 x, y, z (SIZE 8): the values 0..11 in order, 2 x 2 points."""
    path = _binary_pcd(tmp_path / "d.pcd", np.arange(12.0).reshape(4, 3), size=8, width=2,
                       height=2)
    np.testing.assert_array_equal(read_points(path), np.arange(12.0).reshape(4, 3))
    np.testing.assert_array_equal(read_cloud(str(path)), np.arange(12.0).reshape(4, 3))
    np.testing.assert_array_equal(load_pcd(path), np.arange(12.0).reshape(2, 2, 3))


def test_compressed_pcd_and_ply(tmp_path):
    """(ascii PCDs: test_grounding_cli.py)"""
    pts = np.random.default_rng(0).normal(size=(20, 3)).astype(np.float32)
    cloud = o3d.t.geometry.PointCloud(o3d.core.Tensor(pts))
    o3d.t.io.write_point_cloud(str(tmp_path / "z.pcd"), cloud, compressed=True)
    assert pcd_header(tmp_path / "z.pcd")["DATA"] == ["binary_compressed"]
    np.testing.assert_array_equal(read_points(tmp_path / "z.pcd"), pts)
    o3d.t.io.write_point_cloud(str(tmp_path / "p.ply"), cloud)
    np.testing.assert_allclose(read_cloud(str(tmp_path / "p.ply")), pts)


def test_bad_files_raise_bad_input(tmp_path):
    with pytest.raises(BadInput, match="does not exist"):
        read_points(tmp_path / "none.pcd")
    (tmp_path / "g.pcd").write_text("garbage\n")
    (tmp_path / "g.txt").write_text("1 2 3\n")
    with pytest.raises(BadInput, match="no points read"):
        read_points(tmp_path / "g.pcd")
    trunc = _binary_pcd(tmp_path / "t.pcd", np.zeros((4, 3)))
    trunc.write_bytes(trunc.read_bytes()[:-20])
    with pytest.raises(BadInput, match="no points read"):
        load_pcd(trunc)
    with pytest.raises(BadInput, match="no points read"):
        read_points(_binary_pcd(tmp_path / "f.pcd", np.zeros((2, 3)), fields="a b c"))
    with pytest.raises(BadInput, match="points read for WIDTH 5"):
        load_pcd(_binary_pcd(tmp_path / "w.pcd", np.zeros((4, 3)), width=5))
    with pytest.raises(BadInput, match="not a point-cloud file"):
        read_points(tmp_path / "g.txt")
