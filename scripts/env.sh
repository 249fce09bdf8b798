# Source this file to get the project's environment: ROS, the venv, the catkin devel space.
#   source scripts/env.sh
# Used by the safe-teleop wrapper, the test and demo scripts. Safe to source twice.
_st_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_st_nounset=0
case $- in *u*) _st_nounset=1; set +u ;; esac
# catkin's setup scripts parse "$@": source them from a function called without arguments,
# so they never see the arguments of whoever sourced this file.
_st_source_noargs() { source "$_st_file"; }
if [ -f /opt/ros/noetic/setup.bash ] && [ -z "${ROS_DISTRO:-}" ]; then
  _st_file=/opt/ros/noetic/setup.bash; _st_source_noargs
fi
if [ -f "$_st_root/.venv/bin/activate" ]; then
  _st_file="$_st_root/.venv/bin/activate"; _st_source_noargs
fi
if [ -f "$_st_root/catkin_ws/devel/setup.bash" ]; then
  _st_file="$_st_root/catkin_ws/devel/setup.bash"; _st_source_noargs
fi
export SAFE_TELEOP_ROOT="$_st_root"
case ":${PYTHONPATH:-}:" in
  *":$_st_root/build/python:"*) ;;
  *) export PYTHONPATH="$_st_root/build/python${PYTHONPATH:+:$PYTHONPATH}" ;;
esac
[ "$_st_nounset" = 1 ] && set -u
unset -f _st_source_noargs
unset _st_root _st_nounset _st_file
