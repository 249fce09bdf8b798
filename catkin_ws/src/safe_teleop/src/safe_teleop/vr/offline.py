"""Run the VR core over a whole recorded stream (``safe-teleop vr-replay``, tests, calibration).

The robot is taken to follow its references perfectly (no end-effector poses are given, so a
re-engagement starts from the held reference), unless fixed end-effector poses are passed.
"""

from typing import Any, Dict, List, Optional

from safe_teleop.vr.core import Pose, StepOutput, VrCore
from safe_teleop.vr.data import ControllerSample
from safe_teleop.vr.params import ARMS


def run_stream(core: VrCore, samples: List[ControllerSample],
               ee_poses: Optional[Dict[str, Pose]] = None) -> Dict[str, Any]:
    """Feed every sample in order; the ``vr-replay`` JSON (docs/architecture.md, "CLI")."""
    refs: Dict[str, List[Dict[str, Any]]] = {a: [] for a in ARMS}
    gripper: List[Dict[str, Any]] = []
    ptt: List[Dict[str, Any]] = []
    haptics: List[Dict[str, Any]] = []
    events: List[Dict[str, Any]] = []

    def collect(out: StepOutput, arm: str) -> None:
        for e in out.events:
            events.append(e.as_dict())
        for h in out.haptics:
            haptics.append({"t": h.t, "arm": h.arm, "intensity": h.intensity})
        if out.gripper_closed is not None:
            gripper.append({"t": out.reference.t, "arm": arm, "closed": out.gripper_closed})
        if out.ptt is True:
            ptt.append({"start": out.reference.t, "end": None})
        elif out.ptt is False and ptt:
            ptt[-1]["end"] = out.reference.t

    for sample in samples:
        for arm, out in core.tick(sample.t).items():
            collect(out, arm)
        ee = None if ee_poses is None else ee_poses.get(sample.device)
        out = core.update(sample, ee)
        collect(out, sample.device)
        r = out.reference
        refs[sample.device].append({"t": r.t, "pose": r.pose_list(), "engaged": r.engaged})
    return {"references": refs, "gripper": gripper, "ptt": ptt, "haptics": haptics,
            "events": events}
