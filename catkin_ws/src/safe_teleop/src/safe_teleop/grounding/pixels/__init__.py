"""The ``pixels`` grounding backend (no learned weights): support plane, segments, descriptions,
phrase matching. One concept per module: ``plane`` (RANSAC support plane), ``segments``
(depth/colour-aware connected components above it), ``colors`` (CIELAB names), ``describe``
(colour, size, shape, place), ``match`` (phrase -> segment or reason), ``backend`` (the
backend the interface calls)."""

from safe_teleop.grounding.pixels.backend import PixelsBackend

__all__ = ["PixelsBackend"]
