"""``safe-teleop generate-pairs``: the bridge's self-collision pairs from sampled configurations.

    safe-teleop generate-pairs --samples 3000 --seed 0 --always 0.95 \
        --out catkin_ws/src/safe_teleop/config/collision_pairs.yaml     # the default pair list

The way a setup assistant builds a disable-collisions matrix, on the bridge's capsules: sample
random joint configurations (uniform within the limits, torso, arms and head), measure every
capsule pair there with the bridge's own capsule distance, and keep the pairs that can matter.
Dropped: pairs on the same link, on rigidly attached links (no joint between them that moves),
on adjacent links (one moving joint between them); pairs of links with exactly two moving
joints between them whose collision hulls provably never touch over both joint ranges
(``safe_teleop.pair_clearance``: a grid over the two joints plus a bound on what lies between
grid points, a certificate rather than a sample; e.g. arm_*_2_link against its shoulder
housing, which stays 13 mm away while the capsules overlap); pairs in collision in at least
``--always`` of the samples (none on the TIAGo++); pairs never closer than d_i
(``d_influence_m``: never a constraint row). Everything else is kept. Deterministic for a
seed. Writes the collision_pairs.yaml format (explicit capsule names, ``exclude: []``).

Any robot: the pairs are names of the capsules of the URDF it is given, so a robot whose links
differ (PAL grippers instead of Hey5 hands: ``gripper_*`` links) gets its own list; a shipped
list of another robot's names would match nothing there (``doctor --live`` reports that):

    safe-teleop fit-capsules --urdf ROBOT.urdf --out caps.yaml
    safe-teleop generate-pairs --urdf ROBOT.urdf --capsules caps.yaml \
        --ee-links gripper_left_grasping_frame gripper_right_grasping_frame --out pairs.yaml
"""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop import controller as C

NAME = "generate-pairs"
HELP = "generate the self-collision pair list from sampled configurations (setup-assistant style)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--samples", type=int, default=3000, help="configurations (default 3000)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--always", type=float, default=0.95,
                        help="a pair colliding in at least this fraction is dropped (0.95)")
    parser.add_argument("--out", type=Path, default=None, help="YAML file to write")
    parser.add_argument("--urdf", type=Path, default=None,
                        help="the robot's URDF (default: the TIAGo++ of example-robot-data); "
                        "pairs are made of ITS capsules, so any robot gets its own names")
    parser.add_argument("--capsules", type=Path, default=None,
                        help="its capsules.yaml (default: config/capsules.yaml, or with --urdf "
                        "capsules fitted to it now, as fit-capsules does)")
    parser.add_argument("--ee-links", nargs=2, default=None, metavar=("LEFT", "RIGHT"),
                        help="end-effector links of that URDF (default: bridge.yaml's)")
    parser.add_argument("--clearance-geometry", choices=("mesh", "hull"), default="mesh",
                        help="what a two-joint pair must provably never touch on to be dropped: "
                        "the collision meshes (default, the robot's collision geometry) or "
                        "their convex hulls (what pybullet collides; drops fewer pairs)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    import tempfile

    from safe_teleop import capsules, robot_model
    from safe_teleop.errors import BadInput

    command = ("safe-teleop generate-pairs --samples %d --seed %d --always %g "
               "--clearance-geometry %s" % (args.samples, args.seed, args.always,
                                            args.clearance_geometry))
    urdf_xml = None
    caps_path = args.capsules or C.CAPSULES_YAML
    with tempfile.TemporaryDirectory() as tmp:
        if args.urdf is not None:
            if not args.urdf.is_file():
                raise BadInput("URDF not found: %s" % args.urdf)
            urdf_xml = args.urdf.read_text()
            command += " --urdf %s" % args.urdf
            if args.capsules is None:
                fits = capsules.fit_urdf(robot_model.resolve_uris(urdf_xml, "path"))
                caps_path = Path(tmp) / "capsules.yaml"
                capsules.write_capsules(fits, caps_path, source=args.urdf.name)
        if args.capsules is not None:
            command += " --capsules %s" % args.capsules
        if args.ee_links:
            command += " --ee-links %s %s" % tuple(args.ee_links)
        result = C.generate_self_pairs(samples=args.samples, seed=args.seed,
                                       always=args.always, urdf_xml=urdf_xml,
                                       capsules_path=caps_path,
                                       ee_links=tuple(args.ee_links) if args.ee_links else None,
                                       clearance_geometry=args.clearance_geometry)
    if args.out is not None:
        C.write_pairs_yaml(args.out, result, command + " --out " + str(args.out))
    return {"command": command, "kept": len(result["pairs"]), "counts": result["counts"],
            "out": str(args.out) if args.out else None}
