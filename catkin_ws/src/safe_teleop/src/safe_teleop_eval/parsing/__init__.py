"""safe_teleop_eval.parsing."""
