"""safe_teleop_eval.grounding."""
