"""Colour names from pixels: sRGB -> CIELAB (D65) and named prototypes, robust to shading.

Shading (a face turned away from the light) scales an object's linear RGB by a factor k. In
CIELAB that lowers L and shrinks a, b by about k^(1/3) alike, so the *chromaticity*
``(a, b) / (L + 10)`` barely moves: it is what the segmenter compares across a colour edge. The
name of a segment is taken from its lit pixels (the upper part of its L distribution), where
the rendered colour is closest to the surface colour. A colour is named in the feature space
``(L_lit, chromaticity)``: ``L_lit`` the 95th percentile of the segment's lightness, the
chromaticity the median of its lit pixels' (their L at or above the ``LIT_QUANTILE``
quantile). Lightness weighs ``L_WEIGHT`` against the chroma axes, since shading moves it most;
it still tells the pairs that differ mostly in lightness (white / gray, orange / brown).
"""

from typing import Dict, List, Tuple

import numpy as np

# Named prototypes, sRGB in [0, 1] (a lit surface of that colour).
PROTOTYPES_SRGB: Dict[str, Tuple[float, float, float]] = {
    "red": (0.85, 0.12, 0.12),
    "orange": (0.97, 0.52, 0.07),
    "yellow": (0.95, 0.83, 0.08),
    "green": (0.25, 0.68, 0.20),
    "blue": (0.10, 0.25, 0.85),
    "purple": (0.50, 0.15, 0.60),
    "pink": (1.00, 0.60, 0.75),
    "brown": (0.50, 0.30, 0.12),
    "white": (0.94, 0.94, 0.92),
    "gray": (0.42, 0.42, 0.44),
    "black": (0.08, 0.08, 0.08),
}
# words a person may use for a prototype
SYNONYMS: Dict[str, str] = {"grey": "gray", "silver": "gray", "violet": "purple",
                            "magenta": "pink", "golden": "yellow", "gold": "yellow",
                            "scarlet": "red", "crimson": "red", "navy": "blue",
                            "cyan": "blue", "lime": "green", "tan": "brown", "beige": "white",
                            "cream": "white", "ivory": "white"}
L_WEIGHT = 0.4          # weight of lightness against the chroma axes in a naming distance
LIT_QUANTILE = 0.6      # a segment's colour: median of its pixels above this L quantile

_LINEAR = np.array([(c / 255.0) / 12.92 if c / 255.0 <= 0.04045
                    else ((c / 255.0 + 0.055) / 1.055) ** 2.4 for c in range(256)],
                   dtype=np.float32)
_RGB_TO_XYZ = np.array([[0.4124564, 0.3575761, 0.1804375],
                        [0.2126729, 0.7151522, 0.0721750],
                        [0.0193339, 0.1191920, 0.9503041]], dtype=np.float32)
_WHITE = np.array([0.95047, 1.0, 1.08883], dtype=np.float32)


def _f(t: np.ndarray) -> np.ndarray:
    d = 6.0 / 29.0
    return np.where(t > d ** 3, np.cbrt(t), t / (3 * d * d) + 4.0 / 29.0)


def rgb_to_lab(rgb: np.ndarray) -> np.ndarray:
    """CIELAB (D65) of sRGB uint8 colours (..., 3) -> float32 (..., 3): L in [0, 100]."""
    lin = _LINEAR[np.asarray(rgb, dtype=np.uint8)]
    xyz = lin @ _RGB_TO_XYZ.T / _WHITE
    fx, fy, fz = _f(xyz[..., 0]), _f(xyz[..., 1]), _f(xyz[..., 2])
    return np.stack([116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)],
                    axis=-1).astype(np.float32)


_LUT_BITS = 6
_LUT = None  # type: object
_CHROMA_LUT = None  # type: object


def rgb_to_lab_fast(rgb: np.ndarray) -> np.ndarray:
    """``rgb_to_lab`` through a table of 64 levels per channel (built on first use, 3 MB):
    at most about 1 Lab unit off, several times faster on many pixels (N, 3) uint8."""
    key = _lut_key(rgb)
    return np.take(_LUT, key, axis=0)  # type: ignore[call-overload]


def rgb_to_lab_chroma_fast(rgb: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """``rgb_to_lab_fast(rgb)`` and its ``chromaticity`` (tabled too: the same values)."""
    return lab_chroma_of_keys(_lut_key(rgb))


def lab_chroma_of_keys(key: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Lab (..., 3) and chromaticity (..., 2) of table rows ``key`` (``lut_keys``): the values
    of ``rgb_to_lab_chroma_fast`` (``np.take``: the same rows as indexing, several times
    faster on many pixels)."""
    _lut_key(np.zeros((1, 3), dtype=np.uint8))       # the tables, built on first use
    return (np.take(_LUT, key, axis=0),  # type: ignore[call-overload]
            np.take(_CHROMA_LUT, key, axis=0))  # type: ignore[call-overload]


def lut_keys(rgb: np.ndarray) -> np.ndarray:
    """The colour-table row (int32) of every colour of ``rgb`` (..., 3) uint8, for
    ``lab_chroma_of_keys``: an image's keys once, then those of any of its pixels by index."""
    return _lut_key(rgb)


def _lut_key(rgb: np.ndarray) -> np.ndarray:
    """The table row of each colour (builds the tables on first use)."""
    global _LUT, _CHROMA_LUT
    if _LUT is None:
        levels = np.arange(1 << _LUT_BITS, dtype=np.int64)
        centre = np.clip((levels << (8 - _LUT_BITS)) + (1 << (7 - _LUT_BITS)), 0, 255)
        grid = np.stack(np.meshgrid(centre, centre, centre, indexing="ij"), axis=-1)
        _LUT = rgb_to_lab(grid.reshape(-1, 3).astype(np.uint8))
        _CHROMA_LUT = chromaticity(_LUT)
    q = np.asarray(rgb, dtype=np.uint8) >> (8 - _LUT_BITS)
    return (q[..., 0].astype(np.int32) << (2 * _LUT_BITS)) | (q[..., 1].astype(np.int32)
                                                             << _LUT_BITS) | q[..., 2]


def chromaticity(lab: np.ndarray) -> np.ndarray:
    """Shading-invariant chroma (..., 2): (a, b) * 50 / (L + 10)."""
    return lab[..., 1:] * (50.0 / (lab[..., :1] + 10.0))


def feature_of_lab(lab: np.ndarray) -> np.ndarray:
    """The naming feature (L, chromaticity a, chromaticity b) of one Lab colour (3,)."""
    lab = np.asarray(lab, dtype=np.float32)
    return np.concatenate([lab[:1], chromaticity(lab[None, :])[0]])


def feature_of_rgb(rgb: Tuple[int, int, int]) -> np.ndarray:
    """The naming feature of an sRGB uint8 colour (a declared object colour)."""
    return feature_of_lab(rgb_to_lab(np.array([rgb], dtype=np.uint8))[0])


PROTOTYPES_LAB: Dict[str, np.ndarray] = {
    name: rgb_to_lab(np.array([[round(c * 255) for c in rgb]], dtype=np.uint8))[0]
    for name, rgb in PROTOTYPES_SRGB.items()}
NAMES: List[str] = list(PROTOTYPES_SRGB)
_PROTO = np.stack([feature_of_lab(PROTOTYPES_LAB[n]) for n in NAMES])


def canonical(word: str) -> str:
    """The prototype a colour word names ("grey" -> "gray"), or "" when it is no colour."""
    word = word.lower()
    if word in PROTOTYPES_SRGB:
        return word
    return SYNONYMS.get(word, "")


def segment_feature(lab_pixels: np.ndarray) -> np.ndarray:
    """The naming feature of a segment from its pixels' Lab (N, 3): (95th percentile of L,
    median chromaticity of the lit pixels)."""
    L = lab_pixels[:, 0]
    lit = lab_pixels[L >= np.quantile(L, LIT_QUANTILE)]
    med = np.median(lit if len(lit) else lab_pixels, axis=0)
    return np.concatenate([[np.quantile(L, 0.95)], chromaticity(med[None, :])[0]]).astype(
        np.float32)


def feature_distance(f: np.ndarray, g: np.ndarray) -> float:
    """Distance of two naming features (lightness weighted ``L_WEIGHT``)."""
    d = np.asarray(f, dtype=np.float32) - np.asarray(g, dtype=np.float32)
    d[0] *= L_WEIGHT
    return float(np.sqrt((d * d).sum()))


def name_distances(feature: np.ndarray) -> Dict[str, float]:
    """Distance of one naming feature to every prototype."""
    d = _PROTO - np.asarray(feature, dtype=np.float32)[None, :]
    d[:, 0] *= L_WEIGHT
    dist = np.sqrt((d * d).sum(axis=1))
    return {n: float(v) for n, v in zip(NAMES, dist)}


def rgb_of_color(color: object) -> Tuple[int, int, int]:
    """sRGB uint8 of a declared colour: RGB(A) floats in [0, 1] or ints in [0, 255]."""
    values = [float(v) for v in list(color)[:3]]  # type: ignore[call-overload]
    if max(values) <= 1.0:
        values = [v * 255.0 for v in values]
    return tuple(int(round(min(max(v, 0.0), 255.0))) for v in values)  # type: ignore[return-value]
