"""``safe-teleop ground RGB.png --cloud CLOUD.{npy,pcd} --phrase TEXT``: phrases -> 3-D points.

Prints ``detections: [{phrase, score, box, label, point_count, points}]`` (points in the
cloud's camera frame, m), ``not_found``, ``backend`` and ``seconds``. The ``oracle`` backend
(simulation only) needs ``--segmentation SEG.npy`` (H, W) int body ids and ``--objects`` (a
JSON/YAML file or inline JSON: ``[{"id": 2, "name": "ketchup", "description": "..."}]``).
"""

import argparse
from pathlib import Path
from typing import Any, Dict

import numpy as np

from safe_teleop.errors import BadInput

NAME = "ground"
HELP = "ground phrases in an RGB image + organized cloud (oracle or Grounding DINO + SAM)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("rgb", type=Path, metavar="RGB.png", help="the camera image (RGB)")
    parser.add_argument("--cloud", type=Path, required=True, metavar="CLOUD.{npy,pcd}",
                        help="organized cloud registered to the image (H x W points, m)")
    parser.add_argument("--phrase", action="append", required=True, metavar="TEXT",
                        help="what to find; repeat for several (all in one detector call)")
    parser.add_argument("--backend", choices=("pixels", "oracle", "transformers"), default=None,
                        help="grounding backend (default: the config's, else pixels)")
    parser.add_argument("--config", type=Path, metavar="YAML",
                        help="grounding parameters (the keys of config/segmentation.yaml's "
                             "grounding block)")
    parser.add_argument("--segmentation", type=Path, metavar="SEG.npy",
                        help="oracle: (H, W) int body ids of the rendered frame")
    parser.add_argument("--objects", metavar="FILE|JSON",
                        help="oracle: object table [{id, name, description}]; pixels: the "
                             "known objects [{name, description}] (file or JSON)")
    parser.add_argument("--detector-model", help="Grounding DINO hub id or local directory")
    parser.add_argument("--mask-model", help="SAM hub id or local directory")
    parser.add_argument("--mask-backend", choices=("sam", "sam2", "box"))
    parser.add_argument("--box-threshold", type=float, help="box confidence threshold [0, 1]")
    parser.add_argument("--text-threshold", type=float, help="token probability threshold [0, 1]")
    parser.add_argument("--device", choices=("auto", "cpu", "cuda"))
    parser.add_argument("--no-points", action="store_true",
                        help="leave the point lists out of the output (counts stay)")


def _load_params(args: argparse.Namespace):
    from safe_teleop.grounding.params import GroundingParams

    values: Dict[str, Any] = {}
    if args.config:
        import yaml

        try:
            doc = yaml.safe_load(args.config.read_text()) or {}
        except (OSError, yaml.YAMLError) as exc:
            raise BadInput("cannot read config %s: %s" % (args.config, exc)) from exc
        values = dict(doc.get("grounding", doc)) if isinstance(doc, dict) else {}
    for key in ("backend", "detector_model", "mask_model", "mask_backend", "box_threshold",
                "text_threshold", "device"):
        value = getattr(args, key)
        if value is not None:
            values[key] = value
    return GroundingParams.from_dict(values)


def _load_objects(spec: str) -> Any:
    import yaml

    path = Path(spec)
    text = path.read_text() if path.is_file() else spec
    try:
        return yaml.safe_load(text)   # JSON is YAML
    except yaml.YAMLError as exc:
        raise BadInput("--objects is neither a readable file nor JSON: %s" % exc) from exc


def _load_rgb(path: Path) -> np.ndarray:
    from PIL import Image

    if not path.is_file():
        raise BadInput("image %s does not exist" % path)
    try:
        with Image.open(str(path)) as img:
            return np.asarray(img.convert("RGB"), dtype=np.uint8)
    except OSError as exc:
        raise BadInput("cannot read image %s: %s" % (path, exc)) from exc


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.grounding import ground, make_backend
    from safe_teleop.grounding.cloud_io import load_cloud

    params = _load_params(args)
    rgb = _load_rgb(args.rgb)
    cloud = load_cloud(args.cloud)
    segmentation = objects = None
    if params.backend == "oracle":
        if args.segmentation is None or args.objects is None:
            raise BadInput("the oracle backend (simulation only) needs --segmentation SEG.npy "
                           "and --objects; for real images use --backend transformers")
        try:
            segmentation = np.load(str(args.segmentation), allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise BadInput("cannot read segmentation %s: %s" % (args.segmentation, exc)) from exc
        objects = _load_objects(args.objects)
    elif params.backend == "pixels" and args.objects is not None:
        objects = _load_objects(args.objects)
    backend = make_backend(params, objects)
    result = ground(rgb, cloud, args.phrase, backend, segmentation=segmentation,
                    min_points=params.min_points)
    out = result.as_dict(with_points=not args.no_points)
    out["load_seconds"] = float(getattr(backend, "load_seconds", 0.0))
    return out
