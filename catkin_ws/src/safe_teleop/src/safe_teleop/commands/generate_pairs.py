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

On the running robot (the README recipe), after ``fit-capsules --from-param --set-param NS``:

    safe-teleop generate-pairs --from-param --set-param /safe_teleop_bridge

takes /robot_description, the capsules in NS/capsules and the end-effector links of the robot
profile (/safe_teleop/robot, which must match the URDF: every missing link and joint is named,
exit 2), generates the pairs once (cached by a hash of the URDF, the capsules and the settings
in ~/.ros/safe_teleop/pairs) and sets NS/collision_pairs. ``--use FILE`` loads a list of one's
own instead, after checking that each of its names matches a capsule (exit 2 naming those that
match none).
"""

import argparse
from pathlib import Path
from typing import Any, Dict, List, Optional

from safe_teleop import controller as C

NAME = "generate-pairs"
HELP = "generate the self-collision pair list from sampled configurations (setup-assistant style)"
DEFAULT_CACHE = Path("~/.ros/safe_teleop/pairs")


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
    parser.add_argument("--from-param", action="store_true",
                        help="the running robot: URDF from /robot_description, end-effector "
                        "links from the robot profile /safe_teleop/robot (checked against the "
                        "URDF), capsules from NS/capsules of --set-param when set")
    parser.add_argument("--set-param", default="", metavar="NS",
                        help="set NS/collision_pairs on the ROS master (e.g. /safe_teleop_bridge)")
    parser.add_argument("--cache", type=Path, default=DEFAULT_CACHE,
                        help="with --from-param: cache folder, files named by a hash of the "
                        "URDF, capsules and settings (default %(default)s)")
    parser.add_argument("--use", type=Path, default=None, metavar="FILE",
                        help="with --from-param: load this pair list instead of generating "
                        "one, after checking its names against the capsules")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    if args.from_param:
        return run_from_param(args)
    if args.use is not None or args.set_param:
        from safe_teleop.errors import BadInput

        raise BadInput("--use and --set-param need --from-param")
    return run_files(args)


def run_files(args: argparse.Namespace) -> Dict[str, Any]:
    """The pairs of a URDF file (or the wheel's TIAGo++) and capsules file, written to --out."""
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


def _capsules_from_master(ns: str) -> Optional[List[Dict[str, Any]]]:
    from safe_teleop import robot_profile

    caps = robot_profile.master_param(ns.rstrip("/") + "/capsules") if ns else None
    return caps if isinstance(caps, list) and caps else None


def run_from_param(args: argparse.Namespace) -> Dict[str, Any]:
    """The running robot's pairs: profile checked, generated once per URDF/capsules/settings
    (or ``--use FILE``, checked), optionally set as NS/collision_pairs."""
    import hashlib
    import json
    import tempfile

    import yaml

    from safe_teleop import capsules, live_check, robot_model, robot_profile
    from safe_teleop.commands.fit_capsules import DEFAULT_CACHE as CAPSULE_CACHE
    from safe_teleop.commands.fit_capsules import set_master_param
    from safe_teleop.errors import BadInput

    if args.urdf is not None or args.capsules is not None:
        raise BadInput("--from-param takes the URDF and capsules from the ROS master: "
                       "drop --urdf/--capsules")
    raw = robot_model.urdf_source(source="param")[1]
    urdf_where = "/robot_description"
    profile = robot_profile.master_param(robot_profile.PROFILE_PARAM)
    profile_where = robot_profile.PROFILE_PARAM
    if not isinstance(profile, dict):
        raise BadInput("%s is not set: load the robot profile first (rosparam load "
                       "config/robot.yaml /safe_teleop, or robot_pal_gripper.yaml)"
                       % robot_profile.PROFILE_PARAM)
    robot_profile.require_match(profile, raw, profile_where, urdf_where)
    ee = tuple(args.ee_links) if args.ee_links else (str(profile["ee_links"]["left"]),
                                                       str(profile["ee_links"]["right"]))
    text = robot_model.resolve_uris(raw, "path")
    caps = _capsules_from_master(args.set_param)
    caps_where = args.set_param.rstrip("/") + "/capsules"
    if caps is None:
        caps_where = "fitted to /robot_description"
        caps = capsules.fit_cached(text, CAPSULE_CACHE)[1]
    result = {"urdf": urdf_where, "urdf_sha256_16": robot_model.urdf_hash(raw),
              "profile": profile_where, "ee_links": list(ee),
              "capsules": caps_where}  # type: Dict[str, Any]
    if args.use is not None:
        if not args.use.is_file():
            raise BadInput("pair list not found: %s" % args.use)
        data = yaml.safe_load(args.use.read_text()) or {}
        pairs = [list(p[:2]) for p in data.get("pairs") or []]
        exclude = [list(p[:2]) for p in data.get("exclude") or []]
        check = live_check.check_pairs(caps, pairs, exclude)
        if check["patterns_matching_nothing"] or not check["pairs"]:
            raise BadInput("%s does not fit this robot's capsules (%s): %d name(s) match no "
                           "capsule: %s; generate the robot's own list with `safe-teleop "
                           "generate-pairs --from-param --set-param NS`"
                           % (args.use, caps_where, len(check["patterns_matching_nothing"]),
                              ", ".join(check["patterns_matching_nothing"][:12])))
        out_data = {"pairs": pairs, "exclude": exclude}
        result.update(source=str(args.use), cached=False, kept=check["pairs"])
    else:
        settings = [robot_model.urdf_hash(raw), json.dumps(caps, sort_keys=True), str(args.samples),
                    str(args.seed), repr(args.always), args.clearance_geometry, "|".join(ee)]
        key = hashlib.sha256("\n".join(settings).encode("utf-8")).hexdigest()[:16]
        path = Path(args.cache).expanduser() / ("pairs-%s.yaml" % key)
        hit = path.is_file()
        if not hit:
            with tempfile.TemporaryDirectory() as tmp:
                caps_path = Path(tmp) / "capsules.yaml"
                caps_path.write_text(yaml.safe_dump({"capsules": caps}, sort_keys=False))
                generated = C.generate_self_pairs(samples=args.samples, seed=args.seed,
                                                  always=args.always, urdf_xml=raw,
                                                  capsules_path=caps_path, ee_links=ee,
                                                  clearance_geometry=args.clearance_geometry)
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp_out = path.with_suffix(".tmp")
            C.write_pairs_yaml(tmp_out, generated,
                               "safe-teleop generate-pairs --from-param --samples %d --seed %d "
                               "--always %g --clearance-geometry %s (URDF sha256 %s, ee %s %s)"
                               % (args.samples, args.seed, args.always,
                                  args.clearance_geometry, robot_model.urdf_hash(raw), *ee))
            tmp_out.replace(path)  # atomic: a concurrent reader sees the whole file or none
        pairs = [list(p) for p in C.load_pair_patterns(path)[0]]
        out_data = {"pairs": pairs, "exclude": []}
        result.update(source=str(path), cached=hit, kept=len(pairs))
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(yaml.safe_dump(out_data, sort_keys=False))
        result["out"] = str(args.out)
    if args.set_param:
        name = args.set_param.rstrip("/") + "/collision_pairs"
        set_master_param(name, out_data)
        result["param"] = name
    return result
