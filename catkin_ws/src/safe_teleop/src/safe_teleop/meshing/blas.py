"""Keep BLAS single-threaded inside ``mesh_object``.

The meshing code does many small matrix products (N x 3 by 3 x k). On a busy machine a
multi-threaded BLAS spends more time handing those to its threads than computing them
(measured: 2-3x slower end to end). threadpoolctl (requirements/meshing.txt) limits BLAS to
one thread for the duration of a call and restores it after; without it nothing changes.
"""

import contextlib
from typing import Any, Optional

_controller: Optional[Any] = None


def single_threaded():
    """Context manager: BLAS limited to one thread inside it (no-op without threadpoolctl)."""
    global _controller
    try:
        import threadpoolctl
    except ImportError:
        return contextlib.nullcontext()
    if _controller is None:
        import numpy  # noqa: F401  (BLAS must be loaded before the controller looks for it)

        _controller = threadpoolctl.ThreadpoolController()
    return _controller.limit(limits=1, user_api="blas")
