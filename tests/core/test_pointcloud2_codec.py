"""safe_teleop.ros_codecs.pointcloud2 with real sensor_msgs/PointCloud2 messages (serialized
and deserialized through genpy, as they travel on a topic)."""

import numpy as np
import pytest
from ros_wire import wire
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Header

from safe_teleop.errors import BadInput
from safe_teleop.ros_codecs import pointcloud2 as pc2


def test_unorganized_round_trip_keeps_nans_and_sets_layout():
    pts = np.random.default_rng(0).normal(size=(50, 3))
    pts[7] = [np.nan, 1.0, 2.0]
    msg = wire(pc2.xyz_to_cloud(pts, Header(frame_id="cam")))
    assert (msg.height, msg.width, msg.point_step, msg.row_step) == (1, 50, 12, 600)
    assert [(f.name, f.offset, f.datatype, f.count) for f in msg.fields] == [
        ("x", 0, PointField.FLOAT32, 1), ("y", 4, PointField.FLOAT32, 1),
        ("z", 8, PointField.FLOAT32, 1)]
    assert msg.header.frame_id == "cam" and not msg.is_bigendian and not msg.is_dense
    back = pc2.cloud_to_xyz(msg)
    assert back.shape == (50, 3) and back.dtype == np.float64
    np.testing.assert_array_equal(back, pts.astype(np.float32).astype(np.float64))
    clean = pc2.cloud_to_xyz(msg, remove_nans=True)
    assert clean.shape == (49, 3) and np.isfinite(clean).all()


def test_dense_flag():
    assert pc2.xyz_to_cloud(np.ones((4, 3)), Header()).is_dense
    grid = np.zeros((2, 2, 3))
    grid[1, 0, 2] = np.inf
    assert not pc2.xyz_to_cloud(grid, Header()).is_dense


def test_organized_xyzrgb_stays_organized():
    """4 rows x 5 columns: the point of row r, column c is (c, r, 1) m, coloured (10 r, 20 c, 7);
    the top-left pixel is invalid (NaN), as a depth camera reports it."""
    H, W = 4, 5
    r, c = np.mgrid[0:H, 0:W]
    grid = np.stack([c, r, np.ones_like(r)], axis=-1).astype(float)
    grid[0, 0] = np.nan
    rgb = np.stack([10 * r, 20 * c, np.full_like(r, 7)], axis=-1).astype(np.uint8)
    msg = wire(pc2.xyz_to_cloud(grid, Header(frame_id="xtion_rgb_optical_frame"), rgb=rgb))
    assert (msg.height, msg.width, msg.point_step, msg.row_step) == (H, W, 16, 16 * W)
    assert [f.name for f in msg.fields] == ["x", "y", "z", "rgb"]
    assert msg.fields[3].datatype == PointField.FLOAT32 and not msg.is_dense
    xyz = pc2.cloud_to_xyz(msg, organized=True, dtype=np.float32)
    assert xyz.shape == (H, W, 3) and xyz.dtype == np.float32
    np.testing.assert_array_equal(xyz, grid.astype(np.float32))
    assert np.isnan(xyz[0, 0]).all() and tuple(xyz[2, 3]) == (3.0, 2.0, 1.0)
    np.testing.assert_array_equal(pc2.cloud_to_rgb(msg), rgb)
    rec = pc2.cloud_to_structured(msg)
    assert rec.shape == (H, W) and rec.dtype.names == ("x", "y", "z", "rgb")
    # PCL's packing: pure red is 0x00FF0000 in the float's bits
    assert pc2.pack_rgb(np.array([255, 0, 0], np.uint8)).view(np.uint32) == 0xFF0000
    with pytest.raises(BadInput, match="organized"):
        pc2.cloud_to_xyz(msg, organized=True, remove_nans=True)


def test_padded_points_and_rows_float64():
    """FLOAT64 x, y, z, a 4-byte rgb and 4 bytes of padding (32 bytes a point), rows padded
    by 16 bytes: only the named bytes are read."""
    H, W = 2, 3
    row_step = 32 * W + 16
    data = bytearray(b"\xab" * (row_step * H))
    expect = np.zeros((H, W, 3))
    for i in range(H):
        for j in range(W):
            expect[i, j] = [i + 0.5, j - 0.25, 10.0 * i + j]
            start = i * row_step + 32 * j
            data[start:start + 24] = np.array(expect[i, j], "<f8").tobytes()
            data[start + 24:start + 28] = np.array([0x102030], "<u4").tobytes()
    fields = [PointField(name=n, offset=8 * k, datatype=PointField.FLOAT64, count=1)
              for k, n in enumerate("xyz")]
    fields.append(PointField(name="rgb", offset=24, datatype=PointField.UINT32, count=1))
    msg = wire(PointCloud2(height=H, width=W, fields=fields, is_bigendian=False,
                            point_step=32, row_step=row_step, data=bytes(data), is_dense=True))
    np.testing.assert_array_equal(pc2.cloud_to_xyz(msg, organized=True), expect)
    np.testing.assert_array_equal(pc2.cloud_to_xyz(msg), expect.reshape(-1, 3))
    np.testing.assert_array_equal(pc2.cloud_to_rgb(msg), np.tile([16, 32, 48], (H, W, 1)))


def test_big_endian_message_is_decoded():
    vals = np.array([[1.5, -2.0, 3.25], [0.0, 4.0, -8.5]])
    fields = [PointField(name=n, offset=4 * k, datatype=PointField.FLOAT32, count=1)
              for k, n in enumerate("xyz")]
    fields.append(PointField(name="label", offset=12, datatype=PointField.UINT16, count=1))
    rec = np.zeros(2, dtype=[("x", ">f4"), ("y", ">f4"), ("z", ">f4"), ("label", ">u2"),
                             ("pad", ">u2")])
    rec["x"], rec["y"], rec["z"], rec["label"] = vals[:, 0], vals[:, 1], vals[:, 2], [258, 7]
    msg = wire(PointCloud2(height=1, width=2, fields=fields, is_bigendian=True,
                            point_step=16, row_step=32, data=rec.tobytes()))
    np.testing.assert_array_equal(pc2.cloud_to_xyz(msg), vals)
    out = pc2.cloud_to_structured(msg)
    assert out.dtype["label"].isnative and list(out["label"][0]) == [258, 7]


def test_structured_round_trip_with_a_multi_count_field():
    rec = np.zeros(3, dtype=[("x", "f4"), ("y", "f4"), ("z", "f4"), ("normal", "f4", (3,)),
                             ("ring", "u2")])
    rec["x"] = [1, 2, 3]
    rec["normal"] = [[0, 0, 1], [0, 1, 0], [1, 0, 0]]
    rec["ring"] = [5, 6, 7]
    msg = wire(pc2.structured_to_cloud(rec, Header()))
    assert [(f.name, f.offset, f.datatype, f.count) for f in msg.fields][3:] == [
        ("normal", 12, PointField.FLOAT32, 3), ("ring", 24, PointField.UINT16, 1)]
    back = pc2.cloud_to_structured(msg)
    assert back.shape == (1, 3)
    for name in rec.dtype.names:
        np.testing.assert_array_equal(back[name][0], rec[name])


def test_empty_cloud():
    msg = wire(pc2.xyz_to_cloud(np.zeros((0, 3)), Header()))
    assert pc2.cloud_to_xyz(msg).shape == (0, 3)


def _xyz_fields(datatype=PointField.FLOAT32):
    return [PointField(name=n, offset=4 * k, datatype=datatype, count=1)
            for k, n in enumerate("xyz")]


@pytest.mark.parametrize("msg, match", [
    (PointCloud2(height=1, width=1, point_step=4, data=b"\0" * 4), "no x field"),
    (PointCloud2(height=1, width=1, point_step=8, data=b"\0" * 8,
                 fields=_xyz_fields()[:2]), "no z field"),
    (PointCloud2(height=1, width=1, point_step=12, data=b"\0" * 12,
                 fields=_xyz_fields(PointField.UINT32)), "FLOAT32 or FLOAT64, got UINT32"),
    (PointCloud2(height=1, width=1, point_step=12, data=b"\0" * 12,
                 fields=_xyz_fields()[:2] + [PointField(name="z", offset=8, datatype=9,
                                                        count=1)]), "unknown datatype 9"),
    (PointCloud2(height=1, width=1, point_step=8, data=b"\0" * 8,
                 fields=_xyz_fields()), "outside the point"),
    (PointCloud2(height=1, width=4, point_step=12, row_step=48, data=b"\0" * 40,
                 fields=_xyz_fields()), "too few"),
    (PointCloud2(height=2, width=4, point_step=12, row_step=24, data=b"\0" * 96,
                 fields=_xyz_fields()), "row_step 24 < width 4"),
    (PointCloud2(height=1, width=1, point_step=0, data=b"", fields=_xyz_fields()),
     "point_step"),
])
def test_bad_layouts_raise_clear_errors(msg, match):
    with pytest.raises(BadInput, match=match):
        pc2.cloud_to_xyz(wire(msg))


def test_bad_encoder_input():
    with pytest.raises(BadInput, match="shape"):
        pc2.xyz_to_cloud(np.zeros((4, 2)), Header())
    with pytest.raises(BadInput, match="one \\(r, g, b\\)"):
        pc2.xyz_to_cloud(np.zeros((4, 3)), Header(), rgb=np.zeros((3, 3), np.uint8))
    with pytest.raises(BadInput, match="no PointField datatype"):
        pc2.structured_to_cloud(np.zeros(2, dtype=[("x", "c8")]), Header())
