"""``safe-teleop generate-scene``: a seeded cluttered pick-and-place scene with its operator."""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop.errors import BadInput

NAME = "generate-scene"
HELP = ("generate the seeded pick-and-place scene of a seed (kind and language fixed by the seed, "
        "named objects placed on the careless path, scripted or reactive operator)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--seed", type=int, required=True, help="the seed (same seed, same scene)")
    parser.add_argument("--out", type=Path, required=True, help="scene YAML file to write")
    parser.add_argument("--name", help="scene name (default pick_place_<seed>)")
    parser.add_argument("--no-operator", action="store_true",
                        help="objects and task only, no operator block")
    parser.add_argument("--generator-version", type=int, choices=(1, 2), default=1,
                        help="1: the frozen evaluation set's generator (seeds 0-31, default); "
                        "2: the checked layouts of docs/sim.md 'Generator version 2' (seeds "
                        "32-63)")
    parser.add_argument("--reactive", action="store_true",
                        help="run the reactive operator on the twin with avoidance (needs the C++ "
                        "core) and write its recorded commands as the operator block")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.sim.scenes import generator, operator
    from safe_teleop.sim.scenes.scene import save_scene

    if args.seed < 0:
        raise BadInput("--seed must be >= 0, got %d" % args.seed)
    version = int(getattr(args, "generator_version", 1) or 1)
    if args.no_operator:
        try:
            scene = generator.generate_scene(args.seed, name=args.name, version=version)
        except generator.SynthesisError as exc:
            scene = operator.failed_scene(args.seed, str(exc), version)
    else:
        scene = operator.generate_with_operator(args.seed, reactive=args.reactive,
                                                version=version)
        if args.name:
            scene.name = args.name
    path = save_scene(scene, args.out)
    out: Dict[str, Any] = {"scene": scene.name, "path": str(path), "seed": args.seed,
                           "failed": scene.failed, "meta": scene.meta,
                           "objects": [o.name for o in scene.objects],
                           "speech": [s.text for s in scene.speech],
                           "duration_s": scene.operator.duration()}
    if scene.failed is None:
        out["task"] = [{"arm": t.arm, "pick": t.pick, "place": t.place}
                       for t in scene.task.all()]
    return out
