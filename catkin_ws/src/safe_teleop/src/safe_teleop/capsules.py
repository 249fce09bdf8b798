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

# Links whose collision geometry is not fitted by default: the Hey5 hand's fingers and palm
# (inside the hand safety box), sub-centimetre tool/sensor discs, antennas, wheels and casters
# (at floor level). The finger patterns carry no "hand_" prefix, so they hold whatever the
# hand links are called (a renamed hand; a PAL gripper's fingers are fitted: they have no box).
DEFAULT_EXCLUDE = (
    "*_thumb*", "*_index*", "*_middle*", "*_ring*", "*_little*",
    "*_mrl*", "*_palm_link", "*_tool_link", "wrist_*_ft*", "base_antenna_*",
    "wheel_*", "caster_*", "suspension_*",
)

# Collision meshes fitted as several capsules, by mesh file name (so any URDF that uses the
# mesh gets it): a list of bands along z (m, link frame), each (z_low, z_high, x cuts, y cuts),
# None for unbounded; every cell of a band's x-y grid is one capsule (``fit_grid``). The
# TIAGo++ torso lift core is a narrow column (|y| <= 0.125 m) under a wide chamfered plate
# (|y| <= 0.168 m, from z = -0.225 m up): one capsule around both (r = 0.229 m) reached 9 cm
# beyond the column at the shoulders, where arm_*_2_link moves. The column's two halves and the
# plate's four quarters (6 capsules) cut the mean capsule-minus-mesh distance to the arm links
# and hands from 64 to 43 mm (docs/controller.md, "Geometry", measured on 300 samples).
DEFAULT_SPLIT = {
    "torso_lift_collision_core": [(None, -0.225, [], [0.0]), (-0.225, None, [-0.023], [0.0])],
}  # type: Dict[str, List[Tuple[Optional[float], Optional[float], List[float], List[float]]]]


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


def geometry_mesh(geometry: ET.Element) -> Tuple[np.ndarray, np.ndarray]:
    """(vertices N x 3 in m, triangles M x 3) of a URDF <geometry> element, geometry frame:
    a mesh's own triangles, the convex hull of ``geometry_points`` for a primitive."""
    shape = geometry[0]
    points = geometry_points(geometry)
    if shape.tag == "mesh":
        import trimesh

        filename = shape.get("filename")
        if filename.startswith("file://"):
            filename = filename[len("file://"):]
        faces = np.asarray(trimesh.load(filename, force="mesh").faces, int)
        return points, faces
    from scipy.spatial import ConvexHull

    return points, np.asarray(ConvexHull(points).simplices, int)


def _origin(collision: ET.Element) -> Tuple[np.ndarray, np.ndarray]:
    origin = collision.find("origin")
    xyz = _floats(origin.get("xyz") if origin is not None else None, (0, 0, 0))
    rpy = _floats(origin.get("rpy") if origin is not None else None, (0, 0, 0))
    return _rpy_matrix(rpy), np.array(xyz)


def collision_meshes(urdf_xml: str) -> Dict[str, List[Tuple[np.ndarray, np.ndarray]]]:
    """link name -> list of (vertices N x 3 in m, link frame; triangles M x 3), one per
    <collision> element, in URDF order (the order of ``collision_elements``)."""
    try:
        root = ET.fromstring(urdf_xml)
    except ET.ParseError as exc:
        raise BadInput("URDF is not valid XML: %s" % exc) from exc
    out = {}  # type: Dict[str, List[Tuple[np.ndarray, np.ndarray]]]
    for link in root.findall("link"):
        elements = []
        for collision in link.findall("collision"):
            geometry = collision.find("geometry")
            if geometry is None or len(geometry) == 0:
                continue
            rot, xyz = _origin(collision)
            pts, faces = geometry_mesh(geometry)
            elements.append((pts @ rot.T + xyz, faces))
        if elements:
            out[link.get("name")] = elements
    return out


def collision_sources(urdf_xml: str) -> Dict[str, List[str]]:
    """link name -> per <collision> element (order of ``collision_elements``) the mesh file's
    name without folder and extension, or the primitive's tag (box, sphere, cylinder)."""
    root = ET.fromstring(urdf_xml)
    out = {}  # type: Dict[str, List[str]]
    for link in root.findall("link"):
        names = []
        for collision in link.findall("collision"):
            geometry = collision.find("geometry")
            if geometry is None or len(geometry) == 0:
                continue
            shape = geometry[0]
            names.append(Path(shape.get("filename", "")).stem if shape.tag == "mesh"
                         else shape.tag)
        if names:
            out[link.get("name")] = names
    return out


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


def _capsule_for_axis(points: np.ndarray, axis: np.ndarray,
                      objective: str = "volume") -> Tuple[np.ndarray, np.ndarray, float]:
    """Smallest capsule with the given axis direction (line through the 2D bbox centre):
    smallest volume, or smallest mean ``overhang`` beyond the points (``objective``)."""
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
        base = centre2[0] * u + centre2[1] * v
        if objective == "overhang":
            score = overhang([(base + t0 * axis, base + t1 * axis, radius)], points)[0]
        else:
            score = math.pi * radius ** 2 * length + 4.0 / 3.0 * math.pi * radius ** 3
        if best is None or score < best[0]:
            best = (score, t0, t1, radius)
    _, t0, t1, radius = best
    base = centre2[0] * u + centre2[1] * v
    return base + t0 * axis, base + t1 * axis, float(radius)


def fit_capsule(points: np.ndarray,
                objective: str = "volume") -> Tuple[np.ndarray, np.ndarray, float]:
    """A capsule (p0, p1, radius) containing every row of ``points`` (N x 3), small volume
    (``objective`` "volume") or small mean ``overhang`` beyond the points ("overhang": how
    far it reaches out of them, averaged over directions, what a distance query sees).

    Candidate axes: the principal axes of the points and the frame axes.
    """
    if objective not in ("volume", "overhang"):
        raise BadInput("fit_capsule objective must be 'volume' or 'overhang'")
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
        p0, p1, radius = _capsule_for_axis(points, np.asarray(axis, float), objective)
        if objective == "overhang":
            score = overhang([(p0, p1, radius)], points)[0]
        else:
            score = _capsule_volume(p0, p1, radius)
        if best is None or score < best[0]:
            best = (score, p0, p1, radius)
    return best[1], best[2], best[3]


def _capsule_volume(p0: np.ndarray, p1: np.ndarray, radius: float) -> float:
    """Volume (m^3) of a capsule."""
    return (math.pi * radius ** 2 * float(np.linalg.norm(np.asarray(p1) - np.asarray(p0)))
            + 4.0 / 3.0 * math.pi * radius ** 3)


def clip_polygons(polygons: Sequence[np.ndarray], normal: np.ndarray,
                  offset: float) -> List[np.ndarray]:
    """Each polygon (K x 3 vertices in order, m) cut to the half-space normal . x <= offset
    (Sutherland-Hodgman); polygons entirely outside are dropped. A surface's part in the
    half-space is exactly the union of the clipped polygons."""
    out = []
    for poly in polygons:
        s = poly @ normal - offset
        if np.all(s <= 0.0):
            out.append(poly)
            continue
        if np.all(s > 0.0):
            continue
        kept = []
        for i in range(len(poly)):
            j = (i + 1) % len(poly)
            if s[i] <= 0.0:
                kept.append(poly[i])
            if (s[i] <= 0.0) != (s[j] <= 0.0):
                kept.append(poly[i] + (s[i] / (s[i] - s[j])) * (poly[j] - poly[i]))
        if len(kept) >= 3:
            out.append(np.array(kept))
    return out


def _directions(n: int = 258) -> np.ndarray:
    """``n`` unit vectors spread evenly over the sphere (Fibonacci lattice)."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    rho = np.sqrt(1.0 - z * z)
    return np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=1)


def overhang(fits: Sequence[Tuple[np.ndarray, np.ndarray, float]],
             points: np.ndarray) -> Tuple[float, float]:
    """(mean, max) over directions u of how far the capsules reach beyond ``points`` (m):
    max over capsules of (max(p0.u, p1.u) + radius) minus max over the points of p.u, the
    conservatism a distance query from outside sees in that direction (0: exact)."""
    u = _directions()
    reach = np.max(np.stack([np.maximum(u @ np.asarray(p0), u @ np.asarray(p1)) + r
                             for p0, p1, r in fits]), axis=0)
    excess = reach - np.max(np.asarray(points) @ u.T, axis=0)
    return float(np.mean(excess)), float(np.max(excess))


def fit_capsules_split(vertices: np.ndarray, triangles: np.ndarray, max_pieces: int = 1,
                       min_gain_m: float = 0.003,
                       cuts: int = 39) -> List[Tuple[np.ndarray, np.ndarray, float]]:
    """At most ``max_pieces`` capsules whose union contains the triangle mesh (V x 3 vertices,
    m; F x 3 triangles).

    The mesh is cut greedily by planes normal to the frame axes and to a piece's principal
    axes (``cuts`` positions across the piece); each step keeps the cut that most lowers the
    mean ``overhang`` of the union (how far the capsules reach beyond the mesh, averaged over
    directions), if by at least ``min_gain_m``. A piece is the mesh's triangles clipped to a
    cell (``clip_polygons``: exact), and its capsule contains every vertex of the clipped
    polygons, hence (convex) the piece; so the union contains every triangle of the mesh. For a
    non-convex mesh (a narrow column under a wide plate) the pieces' capsules can lie well
    inside the mesh's convex hull. ``max_pieces`` 1 is ``fit_capsule`` of the vertices.
    """
    vertices = np.asarray(vertices, float)
    polys = [vertices[np.asarray(t)] for t in np.asarray(triangles, int)]
    first = fit_capsule(vertices)
    if not polys or max_pieces <= 1:
        return [first]
    pieces = [(polys, first)]
    current = overhang([first], vertices)[0]
    while len(pieces) < max_pieces:
        best = None  # (mean overhang, piece index, [(polys, fit), (polys, fit)])
        for k, (pp, _) in enumerate(pieces):
            others = [f for i, (_, f) in enumerate(pieces) if i != k]
            pts = np.vstack(pp)
            normals = list(np.eye(3)) + list(
                np.linalg.svd(pts - pts.mean(axis=0), full_matrices=False)[2])
            for normal in normals:
                normal = np.asarray(normal, float) / np.linalg.norm(normal)
                proj = pts @ normal
                lo, hi = float(proj.min()), float(proj.max())
                for f in np.arange(1, cuts + 1) / (cuts + 1.0):
                    offset = lo + f * (hi - lo)
                    below = clip_polygons(pp, normal, offset)
                    above = clip_polygons(pp, -normal, -offset)
                    if not below or not above:
                        continue
                    split = [(below, fit_capsule(np.vstack(below))),
                             (above, fit_capsule(np.vstack(above)))]
                    mean = overhang(others + [x[1] for x in split], vertices)[0]
                    if best is None or mean < best[0]:
                        best = (mean, k, split)
        if best is None or current - best[0] < min_gain_m:
            break
        current, k, split = best
        pieces[k:k + 1] = split
    return [fit for _, fit in pieces]


def fit_grid(vertices: np.ndarray, triangles: np.ndarray,
             bands: Sequence[Tuple[Optional[float], Optional[float], Sequence[float],
                                   Sequence[float]]]) -> List[Tuple[np.ndarray, np.ndarray, float]]:
    """One capsule per non-empty cell of a grid of the triangle mesh (V x 3 m, F x 3).

    ``bands``: (z_low, z_high, x cuts, y cuts) (m, mesh frame; None: unbounded); the bands
    must tile z (each z_high the next z_low, the first z_low and the last z_high None), and
    each band is cut into cells at its x and y cuts. Every triangle is clipped to each cell
    (``clip_polygons``, exact); the cell's capsule (``fit_capsule``) contains every vertex of
    its clipped polygons, hence their convex hull: the union contains every triangle.
    """
    if not bands or bands[0][0] is not None or bands[-1][1] is not None or any(
            bands[i][1] is None or bands[i][1] != bands[i + 1][0]
            for i in range(len(bands) - 1)):
        raise BadInput("split bands must tile z: (None, z1), (z1, z2), ..., (zk, None)")
    polys = [np.asarray(vertices, float)[np.asarray(t)] for t in np.asarray(triangles, int)]
    unit = np.eye(3)

    def band(pp, axis, lo, hi):
        if lo is not None:
            pp = clip_polygons(pp, -unit[axis], -lo)
        if hi is not None:
            pp = clip_polygons(pp, unit[axis], hi)
        return pp

    fits = []
    for z_low, z_high, x_cuts, y_cuts in bands:
        in_z = band(polys, 2, z_low, z_high)
        xs = [None] + sorted(x_cuts) + [None]
        ys = [None] + sorted(y_cuts) + [None]
        for i in range(len(xs) - 1):
            in_x = band(in_z, 0, xs[i], xs[i + 1])
            for j in range(len(ys) - 1):
                cell = band(in_x, 1, ys[j], ys[j + 1])
                if cell:
                    fits.append(fit_capsule(np.vstack(cell)))
    return fits


def point_segment_distances(points: np.ndarray, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """Distance (m) of each point (N x 3) to the segment [p0, p1]."""
    d = np.asarray(p1, float) - np.asarray(p0, float)
    length2 = float(d @ d)
    if length2 == 0.0:
        return np.linalg.norm(points - p0, axis=1)
    s = np.clip((points - p0) @ d / length2, 0.0, 1.0)
    return np.linalg.norm(points - (p0 + s[:, None] * d), axis=1)


def element_of(name: str, link: str) -> Tuple[int, int]:
    """(collision element index, piece index) of a capsule named by ``fit_urdf``: ``link``,
    ``link_<element>`` or ``link_<element>_p<piece>`` (a split element)."""
    rest = name[len(link):].lstrip("_") if name.startswith(link) else ""
    if not rest:
        return 0, 0
    element, _, piece = rest.partition("_p")
    return int(element), int(piece) if piece else 0


def fit_urdf(urdf_xml: str, include: Sequence[str] = ("*",),
             exclude: Sequence[str] = DEFAULT_EXCLUDE,
             split: Optional[Dict[str, Sequence[Tuple[Optional[float], Optional[float],
                                                      Sequence[float], Sequence[float]]]]]
             = None) -> List[CapsuleFit]:
    """One capsule per collision element of every link matching include and not exclude;
    an element whose mesh file name is in ``split`` (default ``DEFAULT_SPLIT``) gets one per
    grid cell (``fit_grid``), named ``<link>_<element>_p<k>``."""
    split = DEFAULT_SPLIT if split is None else split
    meshes = collision_meshes(urdf_xml)
    sources = collision_sources(urdf_xml)
    fits = []
    for link, elements in sorted(collision_elements(urdf_xml).items()):
        if not any(fnmatch.fnmatch(link, pat) for pat in include):
            continue
        if any(fnmatch.fnmatch(link, pat) for pat in exclude):
            continue
        for i, pts in enumerate(elements):
            name = link if len(elements) == 1 else "%s_%d" % (link, i)
            bands = split.get(sources[link][i])
            if bands:
                vertices, triangles = meshes[link][i]
                pieces = fit_grid(vertices, triangles, bands)
                if len(elements) == 1:
                    name = "%s_0" % link
                for k, (p0, p1, radius) in enumerate(pieces):
                    fits.append(CapsuleFit("%s_p%d" % (name, k), link,
                                           tuple(float(v) for v in p0),
                                           tuple(float(v) for v in p1), radius, len(pts)))
                continue
            p0, p1, radius = fit_capsule(pts)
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

    key = hashlib.sha256("\n".join([urdf_xml, "|".join(include), "|".join(exclude),
                                    repr(sorted(DEFAULT_SPLIT.items()))])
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
