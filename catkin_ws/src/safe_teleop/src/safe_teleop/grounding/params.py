"""Parameters of the grounding stage: one dataclass, validated once.

The YAML file ``config/segmentation.yaml`` holds the same keys (every value commented with its
unit); ``GroundingParams.from_dict`` reads it (unknown keys are an error, so typos show).
"""

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Mapping

from safe_teleop.dataclass_params import check_known_keys
from safe_teleop.errors import BadInput

BACKENDS = ("oracle", "transformers", "pixels")
MASK_BACKENDS = ("sam", "sam2", "box")
DEVICES = ("auto", "cpu", "cuda")
DTYPES = ("float32", "float16", "bfloat16")


@dataclass
class GroundingParams:
    """Everything the grounding stage can be told.

    backend: "pixels" (no weights: support plane, segments, colour/shape/place descriptions
        matched to the phrase), "oracle" (simulation: the renderer's segmentation, diagnosis
        only) or "transformers" (Grounding DINO boxes + SAM masks).
    detector_model: Grounding DINO hub id (looked up in the local Hugging Face cache) or a local
        directory holding config.json, the weights and the processor files.
    mask_model: SAM (``sam``) or SAM 2 (``sam2``) hub id or local directory; unused for ``box``.
    mask_backend: "sam", "sam2", or "box" (the detection box itself is the mask: no SAM).
    box_threshold: minimum box confidence in [0, 1] (post_process's ``threshold``).
    text_threshold: minimum token probability in [0, 1] for a box to be given a phrase.
    clip_mask_to_box: keep only the mask pixels inside the detection box (bool).
    min_points: a detection whose mask holds fewer valid 3-D points counts as not found (count).
    device: "auto" (CUDA when torch sees a GPU), "cpu" or "cuda".
    dtype: torch dtype of the models on CUDA ("float32", "float16", "bfloat16"); CPU is float32.
    local_files_only: never reach the network for weights (True; the hub id must be cached).
    warm_up: run one dummy inference when the models load, so the first command is not slow.
    oracle_min_pixels: the oracle ignores objects showing fewer pixels than this (count).
    pixels_min_score: pixels: the best segment must fit the phrase at least this well, [0, 1].
    pixels_max_ratio: pixels: ... and the second best at most this fraction of it, [0, 1]
        (closer is a tie: not grounded).
    """

    backend: str = "pixels"
    detector_model: str = "IDEA-Research/grounding-dino-tiny"
    mask_model: str = "facebook/sam-vit-base"
    mask_backend: str = "sam"
    box_threshold: float = 0.35
    text_threshold: float = 0.25
    clip_mask_to_box: bool = True
    min_points: int = 10
    device: str = "auto"
    dtype: str = "float32"
    local_files_only: bool = True
    warm_up: bool = True
    oracle_min_pixels: int = 20
    pixels_min_score: float = 0.5
    pixels_max_ratio: float = 0.7

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        """Raise BadInput naming the first bad value."""
        if self.backend not in BACKENDS:
            raise BadInput("backend must be one of %s, got %r"
                           % (", ".join(BACKENDS), self.backend))
        if self.mask_backend not in MASK_BACKENDS:
            raise BadInput("mask_backend must be one of %s, got %r"
                           % (", ".join(MASK_BACKENDS), self.mask_backend))
        if self.device not in DEVICES:
            raise BadInput("device must be one of %s, got %r" % (", ".join(DEVICES), self.device))
        if self.dtype not in DTYPES:
            raise BadInput("dtype must be one of %s, got %r" % (", ".join(DTYPES), self.dtype))
        for name in ("box_threshold", "text_threshold", "pixels_min_score", "pixels_max_ratio"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) \
                    or not 0.0 <= value <= 1.0:
                raise BadInput("%s must be in [0, 1], got %r" % (name, value))
        for name in ("min_points", "oracle_min_pixels"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise BadInput("%s must be an integer >= 0, got %r" % (name, value))
        if self.backend == "transformers":
            if not str(self.detector_model).strip():
                raise BadInput("detector_model is empty")
            if self.mask_backend != "box" and not str(self.mask_model).strip():
                raise BadInput("mask_model is empty (use mask_backend: box to go without SAM)")

    @classmethod
    def from_dict(cls, values: Mapping[str, Any]) -> "GroundingParams":
        """From a mapping (YAML, ROS params); unknown keys raise BadInput."""
        check_known_keys(cls, values, "grounding")
        try:
            return cls(**dict(values))
        except TypeError as exc:
            raise BadInput("bad grounding parameters: %s" % exc) from exc

    def as_dict(self) -> Dict[str, Any]:
        return asdict(self)
