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


def run(args: argparse.Namespace) -> Dict[str, Any]:
    command = "safe-teleop generate-pairs --samples %d --seed %d --always %g" % (
        args.samples, args.seed, args.always)
    result = C.generate_self_pairs(samples=args.samples, seed=args.seed, always=args.always)
    if args.out is not None:
        C.write_pairs_yaml(args.out, result, command + " --out " + str(args.out))
    return {"command": command, "kept": len(result["pairs"]), "counts": result["counts"],
            "out": str(args.out) if args.out else None}
