"""Evaluation on the twin: ``replay`` (a scene replayed in lockstep through the C++ controller
and the twin), ``core_adapter`` (the pybind controller behind the replay's interface),
``pipeline`` (the obstacle pipeline's stages run in-process for a replay), ``metrics`` and
``report`` (what a run measured, and its figures).

Imports ``sim.twin``, ``sim.scenes`` and the core packages; only ``sim.config``, the nodes,
the commands and the benchmarks import it."""
