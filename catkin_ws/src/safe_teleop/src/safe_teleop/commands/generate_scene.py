"""``safe-teleop generate-scene``: a seeded cluttered pick-and-place scene with its operator."""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop.errors import BadInput

NAME = "generate-scene"
HELP = "generate a seeded pick-and-place scene (table or shelf, 4-8 objects, synthetic operator)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--seed", type=int, required=True, help="the seed (same seed, same scene)")
    parser.add_argument("--out", type=Path, required=True, help="scene YAML file to write")
    parser.add_argument("--name", help="scene name (default pick_place_<seed>)")
    parser.add_argument("--no-operator", action="store_true",
                        help="objects and task only, no synthetic operator block")
    parser.add_argument("--no-name-hits", action="store_true",
                        help="do not add speech for other objects the careless path would hit")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.sim import generator, operator
    from safe_teleop.sim.scene import save_scene

    if args.seed < 0:
        raise BadInput("--seed must be >= 0, got %d" % args.seed)
    scene = generator.generate_scene(args.seed, name=args.name)
    style = None
    if not args.no_operator:
        style = operator.operator_style(scene, args.seed)
        scene = operator.synthesize_operator(scene, seed=args.seed)
        if not args.no_name_hits:
            scene = operator.name_obstacles_on_path(scene)
    path = save_scene(scene, args.out)
    return {"scene": scene.name, "path": str(path), "seed": args.seed,
            "objects": [o.name for o in scene.objects], "task": {
                "arm": scene.task.arm, "pick": scene.task.pick, "place": scene.task.place},
            "speech": [s.text for s in scene.speech], "operator_style": style,
            "duration_s": scene.operator.duration()}
