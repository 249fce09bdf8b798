"""Keep native libraries from writing on our stdout.

pybullet prints its build time with C ``printf`` when it is imported, which would break the
CLI's contract of exactly one JSON object on stdout. ``import_quietly`` imports a module with
file descriptor 1 pointed at /dev/null for the duration.
"""

import contextlib
import importlib
import os
import sys
from types import ModuleType
from typing import Iterator


@contextlib.contextmanager
def stdout_silenced() -> Iterator[None]:
    """Redirect the process's fd 1 (C and Python writes alike) to /dev/null inside the block."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def import_quietly(name: str) -> ModuleType:
    """``importlib.import_module(name)`` with native stdout output discarded."""
    if name in sys.modules:
        return sys.modules[name]
    with stdout_silenced():
        return importlib.import_module(name)
