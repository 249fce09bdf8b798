"""Capsules fitted conservatively to a URDF's collision geometry (the bridge's link shapes).

A capsule is the set of points within ``radius`` (m) of the segment ``[p0, p1]`` (m, in the
frame of ``link``). ``fit_capsule`` returns a capsule that contains every given point; as a
capsule is convex, it then contains the convex hull of the points, hence the mesh. One capsule is
fitted per selected (link, collision element); the YAML written by ``write_capsules`` is what the
C++ controller loads (``config/capsules.yaml``).
"""

import fnmatch
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import yaml

from safe_teleop.errors import BadInput

# Links whose collision geometry is not fitted by default: fingers (inside the hand safety box),
# the palm (idem), sub-centimetre tool/sensor discs, antennas, wheels and casters (at floor level).
DEFAULT_EXCLUDE = (
    "hand_*_thumb*", "hand_*_index*", "hand_*_middle*", "hand_*_ring*", "hand_*_little*",
    "hand_*_mrl*", "hand_*_palm_link", "*_tool_link", "wrist_*_ft*", "base_antenna_*",
    "wheel_*", "caster_*", "suspension_*",
)


@dataclass
class CapsuleFit:
    """One fitted capsule: radius (m) around [p0, p1] (m, link frame)."""

    name: str
    link: str
    p0: Tuple[float, float, float]
    p1: Tuple[float, float, float]
    radius: float
    points: int  # number of mesh vertices it was fitted to

    def as_dict(self) -> Dict[str, object]:
        """YAML/JSON-ready dict."""
        # Coordinates are rounded to 1 um; the radius is rounded up and grown by 1 um so that
        # the rounded capsule still contains the mesh.
        return {"name": self.name, "link": self.link, "p0": [round(v, 6) for v in self.p0],
                "p1": [round(v, 6) for v in self.p1],
                "radius": math.ceil(self.radius * 1e6 + 1.0) / 1e6}


def _rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    r, p, y = rpy
    cr, sr = math.cos(r), math.sin(r)
    cp, sp = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _floats(text: Optional[str], default: Sequence[float]) -> List[float]:
    if text is None:
        return list(default)
    return [float(v) for v in text.split()]


def geometry_points(geometry: ET.Element) -> np.ndarray:
    """Vertices (N x 3, m, geometry frame) of a URDF <geometry> element's child shape.

    Boxes give their 8 corners, spheres and cylinders a polygonal envelope that contains them
    (circumscribed polygons), meshes their vertices (loaded with trimesh; URIs must be paths).
    """
    import trimesh  # imported here: trimesh is slow to import

    shape = geometry[0]
    if shape.tag == "box":
        sx, sy, sz = _floats(shape.get("size"), (0, 0, 0))
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
        return corners * 0.5 * np.array([sx, sy, sz])
    if shape.tag in ("cylinder", "sphere"):
        radius = float(shape.get("radius"))
        k = 32
        circumscribed = radius / math.cos(math.pi / k)  # polygon that contains the circle
        angles = np.arange(k) * 2 * math.pi / k
        ring = np.stack([np.cos(angles), np.sin(angles)], axis=1) * circumscribed
        if shape.tag == "cylinder":
            half = float(shape.get("length")) / 2
            return np.vstack([np.hstack([ring, np.full((k, 1), z)]) for z in (-half, half)])
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        # Scale so that the polytope's faces lie outside the sphere: vertices on a larger sphere.
        inradius = np.min(np.abs(np.einsum("ij,ij->i", mesh.face_normals,
                                           mesh.vertices[mesh.faces[:, 0]])))
        return np.asarray(mesh.vertices) * (radius / inradius)
    if shape.tag == "mesh":
        filename = shape.get("filename")
        if filename.startswith("file://"):
            filename = filename[len("file://"):]
        if not Path(filename).is_file():
            raise BadInput("collision mesh not found: %s (use a URDF with path URIs)" % filename)
        mesh = trimesh.load(filename, force="mesh")
        scale = np.array(_floats(shape.get("scale"), (1, 1, 1)))
        return np.asarray(mesh.vertices, float) * scale
    raise BadInput("unsupported collision geometry <%s>" % shape.tag)


def collision_elements(urdf_xml: str) -> Dict[str, List[np.ndarray]]:
    """link name -> list of vertex arrays (N x 3, m, link frame), one per <collision> element."""
    try:
        root = ET.fromstring(urdf_xml)
    except ET.ParseError as exc:
        raise BadInput("URDF is not valid XML: %s" % exc) from exc
    out = {}  # type: Dict[str, List[np.ndarray]]
    for link in root.findall("link"):
        elements = []
        for collision in link.findall("collision"):
            geometry = collision.find("geometry")
            if geometry is None or len(geometry) == 0:
                continue
            origin = collision.find("origin")
            xyz = _floats(origin.get("xyz") if origin is not None else None, (0, 0, 0))
            rpy = _floats(origin.get("rpy") if origin is not None else None, (0, 0, 0))
            pts = geometry_points(geometry)
            elements.append(pts @ _rpy_matrix(rpy).T + np.array(xyz))
        if elements:
            out[link.get("name")] = elements
    return out


def _capsule_for_axis(points: np.ndarray, axis: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
    """Smallest-volume capsule with the given axis direction (line through the 2D bbox centre)."""
    axis = axis / np.linalg.norm(axis)
    u = np.cross(axis, [1.0, 0.0, 0.0])
    if np.linalg.norm(u) < 1e-6:
        u = np.cross(axis, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    t = points @ axis
    planar = np.stack([points @ u, points @ v], axis=1)
    centre2 = 0.5 * (planar.min(axis=0) + planar.max(axis=0))
    rho = np.linalg.norm(planar - centre2, axis=1)
    rho_max = float(rho.max())
    best = None
    # Larger radii shorten the segment; try a few and keep the smallest volume.
    for radius in rho_max * np.array([1.0, 1.05, 1.1, 1.2, 1.35, 1.5]) + 1e-9:
        reach = np.sqrt(np.maximum(radius ** 2 - rho ** 2, 0.0))
        # A point is inside iff t0 - reach <= t <= t1 + reach (t0 <= t1): shortest segment.
        t0 = float(np.min(t + reach))
        t1 = float(np.max(t - reach))
        if t0 > t1:  # a sphere is enough: any centre in [t1, t0] works; take the middle
            t0 = t1 = 0.5 * (t0 + t1)
        length = t1 - t0
        volume = math.pi * radius ** 2 * length + 4.0 / 3.0 * math.pi * radius ** 3
        if best is None or volume < best[0]:
            best = (volume, t0, t1, radius)
    _, t0, t1, radius = best
    base = centre2[0] * u + centre2[1] * v
    return base + t0 * axis, base + t1 * axis, float(radius)


def fit_capsule(points: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
    """A capsule (p0, p1, radius) containing every row of ``points`` (N x 3), small volume.

    Candidate axes: the principal axes of the points and the frame axes.
    """
    points = np.asarray(points, float)
    if (points.ndim != 2 or points.shape[1] != 3 or len(points) == 0
            or not np.all(np.isfinite(points))):
        raise BadInput("fit_capsule needs a non-empty finite N x 3 array")
    centred = points - points.mean(axis=0)
    axes = list(np.eye(3))
    if len(points) > 1:
        axes = list(np.linalg.svd(centred, full_matrices=False)[2]) + axes
    best = None
    for axis in axes:
        p0, p1, radius = _capsule_for_axis(points, np.asarray(axis, float))
        volume = math.pi * radius ** 2 * np.linalg.norm(p1 - p0) + 4.0 / 3.0 * math.pi * radius ** 3
        if best is None or volume < best[0]:
            best = (volume, p0, p1, radius)
    return best[1], best[2], best[3]


def point_segment_distances(points: np.ndarray, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """Distance (m) of each point (N x 3) to the segment [p0, p1]."""
    d = np.asarray(p1, float) - np.asarray(p0, float)
    length2 = float(d @ d)
    if length2 == 0.0:
        return np.linalg.norm(points - p0, axis=1)
    s = np.clip((points - p0) @ d / length2, 0.0, 1.0)
    return np.linalg.norm(points - (p0 + s[:, None] * d), axis=1)


def fit_urdf(urdf_xml: str, include: Sequence[str] = ("*",),
             exclude: Sequence[str] = DEFAULT_EXCLUDE) -> List[CapsuleFit]:
    """One capsule per collision element of every link matching include and not exclude."""
    fits = []
    for link, elements in sorted(collision_elements(urdf_xml).items()):
        if not any(fnmatch.fnmatch(link, pat) for pat in include):
            continue
        if any(fnmatch.fnmatch(link, pat) for pat in exclude):
            continue
        for i, pts in enumerate(elements):
            p0, p1, radius = fit_capsule(pts)
            name = link if len(elements) == 1 else "%s_%d" % (link, i)
            fits.append(CapsuleFit(name, link, tuple(float(v) for v in p0),
                                   tuple(float(v) for v in p1), radius, len(pts)))
    if not fits:
        raise BadInput("no link with collision geometry matched the selection")
    return fits


def write_capsules(fits: Sequence[CapsuleFit], path: Path, source: str = "") -> None:
    """Write ``capsules.yaml``: {capsules: [{name, link, p0, p1, radius}]} (m, link frames)."""
    header = ("# Capsules of the robot links for the bridge's collision avoidance, written by\n"
              "# `safe-teleop fit-capsules`%s. Each: name, link (URDF frame), p0/p1 segment ends\n"
              "# (m, link frame), radius (m). Fitted to contain the link's collision mesh.\n"
              % ((" from " + source) if source else ""))
    body = yaml.safe_dump({"capsules": [f.as_dict() for f in fits]}, sort_keys=False,
                          default_flow_style=None, width=100)
    Path(path).write_text(header + body)


def load_capsules(path: Path) -> List[Dict[str, object]]:
    """Read ``capsules.yaml`` into a list of dicts {name, link, p0, p1, radius}; BadInput if bad."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise BadInput("cannot read capsules file %s: %s" % (path, exc)) from exc
    if not isinstance(data, dict) or not isinstance(data.get("capsules"), list):
        raise BadInput("%s: expected a mapping with a 'capsules' list" % path)
    out = []
    for i, entry in enumerate(data["capsules"]):
        try:
            cap = {"name": str(entry["name"]), "link": str(entry["link"]),
                   "p0": [float(v) for v in entry["p0"]], "p1": [float(v) for v in entry["p1"]],
                   "radius": float(entry["radius"])}
        except (KeyError, TypeError, ValueError) as exc:
            raise BadInput("%s: capsule %d is malformed (%s)" % (path, i, exc)) from exc
        if len(cap["p0"]) != 3 or len(cap["p1"]) != 3 or not cap["radius"] > 0:
            raise BadInput("%s: capsule %s needs 3-vectors p0, p1 and radius > 0"
                           % (path, cap["name"]))
        if not all(math.isfinite(v) for v in cap["p0"] + cap["p1"] + [cap["radius"]]):
            raise BadInput("%s: capsule %s is not finite" % (path, cap["name"]))
        out.append(cap)
    return out


def coverage(urdf_xml: str, caps: Sequence[Dict[str, object]], tol_m: float = 1e-6,
             links: Optional[Sequence[str]] = None) -> Dict[str, Dict[str, object]]:
    """How well the capsules cover each link's collision geometry (``urdf_xml`` with path URIs).

    Per link with collision geometry (every one, or ``links``): ``vertices`` (collision mesh
    vertices, link frame), ``inside`` (fraction within ``tol_m`` of one of the link's capsules,
    0..1), ``max_outside_m`` (largest distance a vertex lies outside them, m) and ``capsules``
    (how many capsules the link has). A link without capsules has ``inside`` 0.
    """
    elements = collision_elements(urdf_xml)
    by_link = {}  # type: Dict[str, List[Dict[str, object]]]
    for cap in caps:
        by_link.setdefault(str(cap["link"]), []).append(cap)
    out = {}
    for link in sorted(elements if links is None else links):
        if link not in elements:
            continue
        points = np.vstack(elements[link])
        mine = by_link.get(link, [])
        if mine:
            outside = np.min(np.stack([
                point_segment_distances(points, np.array(c["p0"], float), np.array(c["p1"], float))
                - float(c["radius"]) for c in mine]), axis=0)
        else:
            outside = np.full(len(points), np.inf)
        out[link] = {"vertices": int(len(points)),
                     "inside": round(float(np.mean(outside <= tol_m)), 4),
                     "max_outside_m": (round(float(max(outside.max(), 0.0)), 4)
                                       if mine else None),
                     "capsules": len(mine)}
    return out


def fit_cached(urdf_xml: str, cache_dir: Path, include: Sequence[str] = ("*",),
               exclude: Sequence[str] = DEFAULT_EXCLUDE,
               source: str = "") -> Tuple[Path, List[Dict[str, object]], bool]:
    """Capsules for ``urdf_xml`` (path URIs), fitted once and cached by the URDF's hash.

    The cache file is ``cache_dir/capsules-<sha256[:16] of URDF, include, exclude>.yaml``.
    Returns (path, capsules as load_capsules gives them, True when it came from the cache).
    """
    import hashlib

    key = hashlib.sha256("\n".join([urdf_xml, "|".join(include), "|".join(exclude)])
                         .encode("utf-8")).hexdigest()[:16]
    path = Path(cache_dir).expanduser() / ("capsules-%s.yaml" % key)
    if path.is_file():
        try:
            return path, load_capsules(path), True
        except BadInput:
            pass  # a torn or foreign file: fit again
    fits = fit_urdf(urdf_xml, include=include, exclude=exclude)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    write_capsules(fits, tmp, source=source)
    tmp.replace(path)  # atomic: a concurrent reader sees the old file or the whole new one
    return path, load_capsules(path), False
