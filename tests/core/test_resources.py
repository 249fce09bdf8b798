"""safe_teleop.resources: the package's share folder (config/, scenes/) without source paths."""

from pathlib import Path

import pytest

from safe_teleop import resources
from safe_teleop.errors import BadInput

PKG = Path(__file__).resolve().parents[2] / "catkin_ws" / "src" / "safe_teleop"


def test_source_tree_share_dir():
    assert resources.share_dir().resolve() == PKG.resolve()
    assert (resources.config_dir() / "bridge.yaml").is_file()
    assert (resources.scenes_dir() / "pick_place_000.yaml").is_file()


def test_override_wins(tmp_path, monkeypatch):
    (tmp_path / "config").mkdir()
    (tmp_path / "package.xml").write_text("<package/>")
    monkeypatch.setenv("SAFE_TELEOP_SHARE", str(tmp_path))
    assert resources.share_dir() == tmp_path


def test_no_package_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setattr(resources, "_candidates", lambda: [tmp_path])
    monkeypatch.setattr(resources, "_from_rospkg", lambda: None)
    with pytest.raises(BadInput, match="SAFE_TELEOP_SHARE"):
        resources.share_dir()
