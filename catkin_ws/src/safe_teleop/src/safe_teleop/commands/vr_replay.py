"""``safe-teleop vr-replay``: what the VR core makes of a recorded controller stream.

Output (docs/architecture.md): ``references: {left: [{t, pose, engaged}], right: [...]}`` (pose =
[x, y, z, qx, qy, qz, qw], world frame), ``gripper: [{t, arm, closed}]`` (each toggle),
``ptt: [{start, end}]`` (end null while still held at the end), ``haptics: [{t, arm,
intensity}]`` (each pulse), ``events: [{t, arm, kind, message}]``. The robot is taken to follow
its references, so a re-engagement starts from the held reference. With ``--calibrate OUT``
the engaged reference positions are also fitted into a workspace box, written to OUT and
returned under ``calibration``.
"""

import argparse
from typing import Any, Dict

from safe_teleop.vr.backends.replay_backend import read_stream
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.calibration import Calibrator
from safe_teleop.vr.core import VrCore
from safe_teleop.vr.offline import run_stream
from safe_teleop.vr.params import load_params
from safe_teleop.vr.workspace import load_box, save_box

NAME = "vr-replay"
HELP = "run the VR core over a recorded controller stream (CSV or bag) and print what it makes"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("stream", metavar="STREAM.csv",
                        help="columns t, device, x, y, z, qx, qy, qz, qw, valid, then the inputs")
    parser.add_argument("--workspace", metavar="BOX.yaml", help="clamp to this workspace box")
    parser.add_argument("--mapping", metavar="BUTTONS.yaml",
                        help="button mapping (default: config/vr_buttons.yaml)")
    parser.add_argument("--params", metavar="VR.yaml",
                        help="VR parameters (default: the built-in defaults, as config/vr.yaml)")
    parser.add_argument("--calibrate", metavar="OUT.yaml",
                        help="also fit a workspace box to the engaged references, write it here")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    params = load_params(args.params)
    mapping = load_mapping(args.mapping)
    box = load_box(args.workspace) if args.workspace else None
    samples = read_stream(args.stream, mapping)
    core = VrCore(params, mapping, box)
    result = run_stream(core, samples)
    if args.calibrate:
        cal = Calibrator(params.world_frame)
        for arm_refs in result["references"].values():
            for r in arm_refs:
                if r["engaged"]:
                    cal.points.append(r["pose"][:3])
        fitted = cal.fit()
        save_box(fitted, args.calibrate)
        result["calibration"] = dict(fitted.as_dict(), file=args.calibrate)
    return result
