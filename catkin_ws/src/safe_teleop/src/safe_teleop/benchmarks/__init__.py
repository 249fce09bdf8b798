"""Benchmarks behind ``safe-teleop bench TARGET``: one module per target.

Each module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and ``run(args) -> dict``
(the figures, printed as JSON). Benchmarks report p50/p99 and run their baseline side by side
in the same process, since the machine is shared and noisy.
"""
