"""``safe-teleop replay SCENE.yaml``: the controller in lockstep with the twin, measured."""

import argparse
from pathlib import Path
from typing import Any, Dict

NAME = "replay"
HELP = ("replay a scene's operator through the controller and the pybullet twin (deterministic); "
        "collided, contacts, min clearance, tracking error, solve times")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", type=Path, help="scene YAML file (docs/architecture.md format)")
    parser.add_argument("--no-avoidance", action="store_true",
                        help="switch obstacle avoidance off (and skip the speech pipeline)")
    parser.add_argument("--controller", choices=("auto", "core", "ik_baseline"), default="auto",
                        help="core: the C++ whole-body QP (default when built); ik_baseline: "
                             "the no-avoidance pinocchio DLS baseline")
    parser.add_argument("--report", type=Path, metavar="DIR",
                        help="write a report (plots, rendered scene, JSON) into DIR")
    parser.add_argument("--config", type=Path, help="sim.yaml to use (default: the package's)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.sim.config import load_sim_config
    from safe_teleop.sim.evaluation import replay as core
    from safe_teleop.sim.scenes.scene import load_scene

    config = load_sim_config(args.config)
    scene = load_scene(args.scene)
    config.replay.controller = args.controller
    return core.replay_scene(scene, avoidance=not args.no_avoidance, params=config.replay,
                             report_dir=args.report)
