"""Subcommands of the ``safe-teleop`` CLI: one module each (see ``safe_teleop.cli``)."""
