"""Screenshots of the X display (imagemagick's `import`) and colour checks, for rviz tests."""

import os
import subprocess
import tempfile
from typing import Optional, Tuple

import numpy as np


def grab(path: Optional[str] = None) -> np.ndarray:
    """Screenshot of the whole $DISPLAY as an HxWx3 uint8 array (also saved to ``path``)."""
    from PIL import Image

    if "DISPLAY" not in os.environ:
        raise RuntimeError("no DISPLAY: run under xvfb-run (scripts/test.sh does)")
    out = path or tempfile.mktemp(suffix=".png")
    subprocess.run(["import", "-window", "root", out], check=True, timeout=30,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return np.asarray(Image.open(out).convert("RGB"))


def count_color(image: np.ndarray, rgb: Tuple[int, int, int], tol: int = 40) -> int:
    """Number of pixels within ``tol`` (per channel) of ``rgb``."""
    diff = np.abs(image.astype(int) - np.asarray(rgb, dtype=int)[None, None, :])
    return int(np.all(diff <= tol, axis=-1).sum())
