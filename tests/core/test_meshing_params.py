"""MesherParams: the paper's defaults, validation once, YAML in config/mesher.yaml."""

import dataclasses
import os

import pytest
import yaml

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MesherParams
from safe_teleop.meshing.params import load_yaml

CONFIG = os.path.join(os.path.dirname(__file__), "..", "..", "catkin_ws", "src", "safe_teleop",
                      "config", "mesher.yaml")


def test_defaults_are_the_papers():
    p = MesherParams().validate()
    assert (p.paper_voxel1_m, p.paper_dbscan_eps_m, p.paper_dbscan_min_points) == (0.02, 0.10, 50)
    assert (p.paper_voxel2_m, p.paper_dense_points) == (0.01, 110_000)
    assert (p.paper_normal_radius_dense_m, p.paper_normal_radius_sparse_m) == (0.10, 0.20)
    assert (p.paper_poisson_depth_dense, p.paper_prune_quantile_dense,
            p.paper_prune_quantile_sparse) == (12, 0.10, 0.85)
    assert (p.paper_max_triangles, p.max_triangles, p.scale) == (5000, 5000, 1.05)


def test_config_file_has_every_parameter_with_the_defaults():
    with open(CONFIG) as f:
        data = yaml.safe_load(f)
    names = {f.name for f in dataclasses.fields(MesherParams)}
    assert set(data["mesher"]) == names
    assert load_yaml(CONFIG) == MesherParams()
    # the world frame comes from safe_teleop.frames (~world_frame, /safe_teleop/world_frame)
    assert "world_frame" not in data and data["pipeline"] in ("fast", "paper", "complete")


def test_every_config_value_is_commented():
    with open(CONFIG) as f:
        for line in f:
            if ":" in line and not line.lstrip().startswith("#") and line.strip() != "mesher:" \
                    and not line.rstrip().endswith(":"):
                assert "#" in line, line


@pytest.mark.parametrize("values, match", [
    ({"no_such_thing": 1}, "unknown"),
    ({"scale": 0.9}, "scale"),
    ({"filter_voxel_m": 0.0}, "filter_voxel_m"),
    ({"filter_voxel_m": float("nan")}, "finite"),
    ({"support_min_frac": 1.5}, "support_min_frac"),
    ({"max_triangles": 4}, "max_triangles"),
    ({"min_points": "many"}, "min_points"),
    ({"min_points": 2.5}, "min_points"),
    ({"filters_enabled": "yes"}, "filters_enabled"),
    ({"paper_poisson_depth_dense": 40}, "Poisson"),
])
def test_bad_values_are_bad_input(values, match):
    with pytest.raises(BadInput, match=match):
        MesherParams.from_dict(values)


def test_from_dict_converts_ints_to_floats():
    p = MesherParams.from_dict({"margin_m": 0, "min_points": 12.0})
    assert isinstance(p.margin_m, float) and p.min_points == 12


def test_load_yaml_errors(tmp_path):
    with pytest.raises(BadInput, match="cannot read"):
        load_yaml(str(tmp_path / "missing.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(BadInput, match="mapping"):
        load_yaml(str(bad))
    flat = tmp_path / "flat.yaml"
    flat.write_text("scale: 1.1\n")
    assert load_yaml(str(flat)).scale == 1.1
