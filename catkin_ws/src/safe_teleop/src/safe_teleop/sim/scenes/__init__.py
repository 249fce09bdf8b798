"""Scenes: ``scene`` (the scene file format: objects, robot, operator, speech, task),
``generator`` and ``layout`` (seeded pick-and-place scenes, the version-2 layout checks),
``operator`` (the synthetic operator's waypoints) and ``reactive`` (the reactive operator).

``scene`` imports only the base. Known upward imports (issue 14, left for a later session):
``layout`` runs the twin and ``evaluation.replay``'s tracking to check a layout, and
``reactive.record_reactive`` records its operator through ``evaluation.replay``."""
