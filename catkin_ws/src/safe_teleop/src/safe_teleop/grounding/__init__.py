"""Open-vocabulary grounding: phrases -> image masks -> 3-D points of the organized cloud.

One interface, ``ground(rgb, cloud_camera, phrases, backend, ...) -> GroundingResult``
(``interface.py``), three backends: ``pixels`` (no learned weights: support plane, segments,
colour / shape / place descriptions matched to the phrase; ``pixels/``), ``transformers``
(Grounding DINO + SAM) and ``oracle`` (the simulator's segmentation, for diagnosis only: named
"oracle" everywhere it appears). Camera
geometry helpers (depth -> organized cloud, mask -> points, pybullet camera matrices) are in
``projection.py``. No module here imports rospy; torch loads only with the transformers backend.
"""

from safe_teleop.grounding.interface import check_image, ground, make_backend
from safe_teleop.grounding.oracle import OracleBackend, OracleObject, objects_from_config
from safe_teleop.grounding.params import GroundingParams
from safe_teleop.grounding.types import Detection, Detection2D, GroundingResult

__all__ = ["ground", "make_backend", "check_image", "GroundingParams", "GroundingResult",
           "Detection", "Detection2D", "OracleBackend", "OracleObject", "objects_from_config"]
