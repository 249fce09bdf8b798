"""Input backends of the VR core. Each one yields ``data.ControllerSample`` objects.

Common interface (duck-typed)::

    backend.start(now_s)                    # begin; now_s is the caller's clock (s)
    backend.poll(now_s) -> [ControllerSample]  # the samples due since the last poll, in order
    backend.clock(now_s) -> float           # the samples' clock at now_s (for timeouts)
    backend.vibrate(pulse: HapticPulse)     # a haptic pulse (ignored where there is no device)
    backend.close()
"""

from safe_teleop.errors import BadInput
from safe_teleop.vr.buttons import ButtonMapping
from safe_teleop.vr.params import VrParams


def make_backend(params: VrParams, mapping: ButtonMapping):
    """The backend named by ``params.backend`` (openvr | replay | scripted).

    The openvr backend raises ``openvr_backend.VrRuntimeUnavailable`` when no VR runtime can be
    used; the replay backend raises BadInput for a missing or malformed stream file.
    """
    if params.backend == "openvr":
        from safe_teleop.vr.backends.openvr_backend import OpenVrBackend

        return OpenVrBackend(mapping)
    if params.backend == "replay":
        from safe_teleop.vr.backends.replay_backend import ReplayBackend, read_stream

        if not params.replay.file:
            raise BadInput("the replay backend needs replay/file (a STREAM.csv or .bag)")
        return ReplayBackend(read_stream(params.replay.file, mapping), params.replay.speed,
                             params.replay.loop)
    if params.backend == "scripted":
        from safe_teleop.vr.backends.scripted_backend import ScriptedBackend, ScriptedOperator

        return ScriptedBackend(ScriptedOperator(params.scripted, mapping), params.rate_hz)
    raise BadInput("unknown VR backend %r" % params.backend)
