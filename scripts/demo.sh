#!/usr/bin/env bash
# The demo: one pick-and-place scene on the pybullet twin of the TIAGo++, headless, with the full
# ROS graph — roscore, sim_node (the twin), safe_teleop_bridge (C++ whole-body QP), speech_node
# (the scene's commands spoken with espeak-ng and recognised offline), command_node (parser),
# segmentation_node (pixels grounding on the twin's camera: no weights), mesher_node, and a replayed operator.
# Then the same scene is replayed in lockstep with and without avoidance, with plots.
#
#   bash scripts/demo.sh [SCENE.yaml]
#
# Environment: SAFE_TELEOP_DEMO_SPEECH=audio|transcript (default audio: espeak-ng -> ASR).
# Runs scripts/setup.sh first when needed. Exits 0 when the live run finished without collision.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
if [ ! -f .venv/.setup-done ]; then
  bash scripts/setup.sh || exit 1
fi
# shellcheck disable=SC1091
source scripts/env.sh
SCENE="${1:-$ROOT/catkin_ws/src/safe_teleop/scenes/pick_place_000.yaml}"
SPEECH="${SAFE_TELEOP_DEMO_SPEECH:-audio}"
REPORT="$ROOT/reports/demo"
rm -rf "$REPORT"; mkdir -p "$REPORT"
export ROS_HOME="$REPORT/ros_home"
# A port of its own, so the demo never talks to another master on this machine.
export ROS_MASTER_URI="http://localhost:${SAFE_TELEOP_DEMO_PORT:-11355}"
START=$(date +%s)
[ -f "$SCENE" ] || { echo "demo: no scene file $SCENE" >&2; exit 2; }

echo "demo: scene $(basename "$SCENE"), speech: $SPEECH; live ROS graph (about 30 s) ..."
timeout 170 roslaunch -p "${ROS_MASTER_URI##*:}" safe_teleop sim.launch graph:=true \
  replay_operator:=true speech_mode:="$SPEECH" replay_delay_s:=8 scene:="$SCENE" \
  shutdown_when_done:=true summary_path:="$REPORT/summary.json" report_dir:="$REPORT/live" \
  >"$REPORT/roslaunch.log" 2>&1
rc=$?
if [ ! -f "$REPORT/summary.json" ]; then
  tail -n 30 "$REPORT/roslaunch.log"
  echo "demo: FAILED: the live graph produced no summary (roslaunch exit $rc, log $REPORT/roslaunch.log)" >&2
  exit 1
fi

echo "demo: lockstep replay of the same scene, with and without avoidance ..."
if ! safe-teleop replay "$SCENE" --report "$REPORT/replay" --json >"$REPORT/replay.json" \
    2>"$REPORT/replay.err"; then
  cat "$REPORT/replay.err" >&2
  echo "demo: FAILED: safe-teleop replay" >&2
  exit 1
fi

if ! safe-teleop replay "$SCENE" --no-avoidance --json >"$REPORT/replay_no_avoidance.json" \
    2>>"$REPORT/replay.err"; then
  cat "$REPORT/replay.err" >&2
  echo "demo: FAILED: safe-teleop replay --no-avoidance" >&2
  exit 1
fi

python3 - "$REPORT" "$(( $(date +%s) - START ))" <<'PY'
import json, os, sys
report, seconds = sys.argv[1], sys.argv[2]
live = json.load(open(os.path.join(report, "summary.json")))
replay = json.load(open(os.path.join(report, "replay.json")))
bare = json.load(open(os.path.join(report, "replay_no_avoidance.json")))
def fmt(d, keys):
    return ", ".join("%s=%s" % (k, d[k]) for k in keys if k in d)
print("demo: operator said: %s" % "; ".join('"%s"' % t for t in live.get("speech", [])))
print("demo: live graph:  " + fmt(live, ["collided", "contacts", "min_clearance_m",
                                         "min_clearance_object", "tracking_rmse_m"]))
print("demo: replay:      " + fmt(replay, ["collided", "contacts", "min_clearance_m",
                                            "tracking_rmse_m", "steps", "solve_us_p50",
                                            "solve_us_p99"]))
print("demo:   obstacles from the pipeline: %s" % ", ".join(
    replay["pipeline"][-1]["obstacles"] if replay.get("pipeline") else []))
print("demo: without avoidance: " + fmt(bare, ["collided", "contacts", "min_clearance_m",
                                               "tracking_rmse_m"]))
print("demo: report in %s (live/, replay/, summary.json, roslaunch.log); %s s" % (report, seconds))
sys.exit(1 if live.get("collided") else 0)
PY
