#!/usr/bin/env bash
# The demo, headless. Runs scripts/setup.sh when needed.
#
# Until the full pilot-study demo lands (issue 8), this is a smoke run of what exists:
#   1. `safe-teleop doctor`: messages and md5sums, the TIAGo++ model through pinocchio,
#      pybullet and urdfdom;
#   2. a live ROS graph: a real roscore, robot_description + robot_state_publisher, /tf checked
#      against pinocchio (the description rostest).
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
if [ ! -f .venv/.setup-done ]; then
  bash scripts/setup.sh || exit 1
fi
# shellcheck disable=SC1091
source scripts/env.sh
REPORT="$ROOT/reports/demo"
mkdir -p "$REPORT"
export ROS_HOME="$REPORT/ros_home"
START=$(date +%s)

echo "demo: 1/2 checking the installation (safe-teleop doctor)"
if ! safe-teleop doctor --json >"$REPORT/doctor.json"; then
  echo "demo: FAILED: safe-teleop doctor (see $REPORT/doctor.json)" >&2
  exit 1
fi
python - "$REPORT/doctor.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
m = d["model"]
print("demo:   moveit_msgs/CollisionObject md5 %s (Noetic: %s)"
      % (d["messages"]["collision_object_md5"], d["messages"]["expected_md5"]))
print("demo:   TIAGo++: %d actuated joints; pinocchio, pybullet and urdfdom agree (%s)"
      % (m["actuated_joints"], ", ".join("%s %.2f s" % kv for kv in m["load_seconds"].items())))
PY

echo "demo: 2/2 live ROS graph: roscore, robot_state_publisher, /tf vs pinocchio"
if ! rostest --text --pkgdir="$ROOT/catkin_ws/src/safe_teleop" --package=safe_teleop \
    tests/rostest/description.test >"$REPORT/ros_graph.log" 2>&1; then
  tail -n 30 "$REPORT/ros_graph.log"
  echo "demo: FAILED: ROS graph check (see $REPORT/ros_graph.log)" >&2
  exit 1
fi
echo "demo:   $(grep -E '^ \* TESTS:' "$REPORT/ros_graph.log" | tail -1 | sed 's/^ \* //') passed on a live graph"
echo "demo: done in $(( $(date +%s) - START )) s; report in $REPORT"
