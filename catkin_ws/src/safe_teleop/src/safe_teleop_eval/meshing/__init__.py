"""safe_teleop_eval.meshing."""
