"""Worker of ``bench pipeline --stage ground --backend NAME --ground-baseline-src DIR``.

Run as a script (``python ground_timing_worker.py BACKEND``) with ``PYTHONPATH`` naming the
``safe_teleop`` package to time: the current one, or an older one exported from git (its
``catkin_ws/src/safe_teleop/src``). It only uses what every version has (``grounding.ground``,
``make_backend``, ``GroundingParams``), so the same worker times old and new code alike.

Protocol, one JSON object per line: the parent writes ``{"frame": path.npz, "phrase": str,
"objects": list or null}`` (a new frame always comes under a new file name); the worker grounds
that one phrase (one command) in that frame and answers ``{"cpu_ms", "wall_ms", "answer",
"stages_cpu_ms", "frames_loaded"}``: the process CPU time and the wall time of the ``ground``
call (ms), what it answered (per detection: phrase, label, score and a digest of its mask and
points; the phrases not found; the notes) to compare versions with, the backend's per-stage
CPU times when it reports them (``last_view.timings_cpu``, s -> ms), and how many frames it
has loaded so far. An empty line or end of input stops it.
"""

import hashlib
import json
import sys
import time


def main() -> int:
    if sys.path and sys.path[0].endswith("benchmarks"):
        del sys.path[0]      # this file's folder: only the package named by PYTHONPATH counts
    import numpy as np

    import safe_teleop
    from safe_teleop.grounding import GroundingParams, ground, make_backend

    backend = make_backend(GroundingParams(backend=sys.argv[1]))
    if hasattr(backend, "warm_up"):
        backend.warm_up()
    sys.stdout.write(json.dumps({"ready": True, "package": safe_teleop.__file__}) + "\n")
    sys.stdout.flush()
    loaded = ("", None, None)
    frames = 0
    for line in sys.stdin:
        if not line.strip():
            break
        req = json.loads(line)
        if req["frame"] != loaded[0]:      # a new frame comes under a new file name
            with np.load(req["frame"]) as data:
                loaded = (req["frame"], data["rgb"], data["cloud"])
            frames += 1
        kwargs = {"objects": req["objects"]} if req.get("objects") is not None else {}
        t0, c0 = time.perf_counter(), time.process_time()
        result = ground(loaded[1], loaded[2], [req["phrase"]], backend, min_points=10, **kwargs)
        cpu = (time.process_time() - c0) * 1e3
        wall = (time.perf_counter() - t0) * 1e3
        answer = [[d.phrase, d.label, repr(float(d.score)),
                   hashlib.sha256(np.packbits(d.mask).tobytes()
                                  + np.ascontiguousarray(d.points).tobytes()).hexdigest()[:16]]
                  for d in result.detections]
        view = getattr(backend, "last_view", None)
        stages = {k: v * 1e3 for k, v in (getattr(view, "timings_cpu", None) or {}).items()}
        sys.stdout.write(json.dumps({"cpu_ms": cpu, "wall_ms": wall, "stages_cpu_ms": stages,
                                     "frames_loaded": frames,
                                     "answer": [answer, result.not_found, result.notes]})
                         + "\n")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
