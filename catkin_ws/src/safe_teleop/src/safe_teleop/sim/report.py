"""Replay reports: plots (SVG, written by hand: no plotting library needed) and PNG renders.

``write_report(dir, scene, runs)`` writes into ``dir``:

* ``clearance.svg``: robot-obstacle clearance (m) over time, one curve per run (with and
  without avoidance), with the zero line (contact);
* ``paths.svg``: top view (world x-y, m) of the working hand's reference and actual paths per
  run, over the objects' footprints;
* ``scene.png``: an overview render of the scene at the start, ``head_camera.png``: the head
  camera's view at the start, ``closest_approach_<run>.png``: the robot at each run's closest
  approach to an obstacle (inside it when the run collided);
* ``results.json`` (every run's JSON) and ``index.html`` tying them together.
"""

import json
import struct
import zlib
from pathlib import Path
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from safe_teleop.sim.metrics import RunMetrics
from safe_teleop.sim.scene import Scene

COLORS = {"with avoidance": "#1f77b4", "without avoidance": "#d62728"}


def write_png(path: Path, rgb: np.ndarray) -> Path:
    """Write an HxWx3 uint8 image as PNG (zlib, filter 0)."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    h, w = rgb.shape[:2]
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    Path(path).write_bytes(png)
    return Path(path)


class _Svg:
    """A tiny SVG line-plot writer (data coordinates -> a W x H pixel box)."""

    def __init__(self, xlim: Tuple[float, float], ylim: Tuple[float, float], title: str,
                 xlabel: str, ylabel: str, width: int = 640, height: int = 400,
                 equal: bool = False) -> None:
        self.w, self.h, self.m = width, height, 55
        (x0, x1), (y0, y1) = xlim, ylim
        if x1 <= x0:
            x1 = x0 + 1.0
        if y1 <= y0:
            y1 = y0 + 1.0
        if equal:  # same scale on both axes
            sx = (x1 - x0) / (width - 2 * self.m)
            sy = (y1 - y0) / (height - 2 * self.m)
            s = max(sx, sy)
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            x0, x1 = cx - s * (width - 2 * self.m) / 2, cx + s * (width - 2 * self.m) / 2
            y0, y1 = cy - s * (height - 2 * self.m) / 2, cy + s * (height - 2 * self.m) / 2
        self.xlim, self.ylim = (x0, x1), (y0, y1)
        self.parts: List[str] = []
        self.legend: List[Tuple[str, str]] = []
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel

    def px(self, x: float, y: float) -> Tuple[float, float]:
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        return (self.m + (x - x0) / (x1 - x0) * (self.w - 2 * self.m),
                self.h - self.m - (y - y0) / (y1 - y0) * (self.h - 2 * self.m))

    def line(self, xs: Sequence[float], ys: Sequence[float], color: str, label: str = "",
             dash: str = "", width: float = 1.5) -> None:
        pts = " ".join("%.1f,%.1f" % self.px(x, y) for x, y in zip(xs, ys))
        style = ' stroke-dasharray="%s"' % dash if dash else ""
        self.parts.append('<polyline fill="none" stroke="%s" stroke-width="%.1f"%s points="%s"/>'
                          % (color, width, style, pts))
        if label:
            self.legend.append((label, color))

    def polygon(self, xs: Sequence[float], ys: Sequence[float], fill: str, label: str = "") -> None:
        pts = " ".join("%.1f,%.1f" % self.px(x, y) for x, y in zip(xs, ys))
        self.parts.append('<polygon fill="%s" fill-opacity="0.6" stroke="#333" '
                          'stroke-width="0.5" points="%s"/>' % (fill, pts))
        if label:
            cx, cy = self.px(float(np.mean(xs)), float(np.mean(ys)))
            self.parts.append('<text x="%.1f" y="%.1f" font-size="9" text-anchor="middle">%s'
                              '</text>' % (cx, cy, label))

    def save(self, path: Path) -> Path:
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
               'font-family="sans-serif">' % (self.w, self.h),
               '<rect width="100%" height="100%" fill="white"/>']
        m = self.m
        out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#000"/>'
                   % (m, m, self.w - 2 * m, self.h - 2 * m))
        for k in range(6):
            xv = x0 + k * (x1 - x0) / 5
            yv = y0 + k * (y1 - y0) / 5
            px, _ = self.px(xv, y0)
            _, py = self.px(x0, yv)
            out.append('<text x="%.1f" y="%d" font-size="10" text-anchor="middle">%.2f</text>'
                       % (px, self.h - m + 14, xv))
            out.append('<text x="%d" y="%.1f" font-size="10" text-anchor="end">%.2f</text>'
                       % (m - 4, py + 3, yv))
        out.append('<text x="%d" y="20" font-size="14" text-anchor="middle">%s</text>'
                   % (self.w // 2, self.title))
        out.append('<text x="%d" y="%d" font-size="11" text-anchor="middle">%s</text>'
                   % (self.w // 2, self.h - 12, self.xlabel))
        out.append('<text x="14" y="%d" font-size="11" text-anchor="middle" '
                   'transform="rotate(-90 14 %d)">%s</text>' % (self.h // 2, self.h // 2,
                                                                self.ylabel))
        out.extend(self.parts)
        for i, (label, color) in enumerate(self.legend):
            y = m + 14 + 14 * i
            out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"/>'
                       % (self.w - m - 150, y - 4, self.w - m - 130, y - 4, color))
            out.append('<text x="%d" y="%d" font-size="10">%s</text>'
                       % (self.w - m - 125, y, label))
        out.append("</svg>")
        Path(path).write_text("\n".join(out))
        return Path(path)


def _footprint(obj: Any) -> Tuple[List[float], List[float]]:
    from safe_teleop.sim.transforms import quat_to_matrix

    R = quat_to_matrix(obj.pose[3:])
    c = np.array(obj.pose[:3])
    if obj.shape == "box":
        hx, hy = obj.size[0] / 2, obj.size[1] / 2
        local = np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]])
    else:
        r = obj.size[0]
        a = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        local = np.stack([r * np.cos(a), r * np.sin(a), 0 * a], axis=1)
    world = local @ R.T + c
    return list(world[:, 0]), list(world[:, 1])


def _hex(color: Sequence[float]) -> str:
    return "#%02x%02x%02x" % tuple(int(255 * min(max(v, 0.0), 1.0)) for v in color[:3])


def clearance_plot(path: Path, runs: Dict[str, RunMetrics]) -> Path:
    """Clearance (m) over time (s) for each run."""
    t_max = max((s.t for m in runs.values() for s in m.samples), default=1.0)
    values = [s.clearance_m for m in runs.values() for s in m.samples] or [0.0]
    svg = _Svg((0.0, t_max), (min(min(values), 0.0) - 0.01, max(values) + 0.01),
               "robot-obstacle clearance", "time (s)", "clearance (m)")
    svg.line([0, t_max], [0, 0], "#000", "contact (0 m)", dash="4,3", width=1.0)
    for label, metrics in runs.items():
        svg.line([s.t for s in metrics.samples], [s.clearance_m for s in metrics.samples],
                 COLORS.get(label, "#2ca02c"), label)
    return svg.save(path)


def paths_plot(path: Path, scene: Scene, runs: Dict[str, RunMetrics]) -> Path:
    """Top view of the working hand's reference and actual paths over the objects."""
    side = scene.task.arm
    xs: List[float] = []
    ys: List[float] = []
    for metrics in runs.values():
        for s in metrics.samples:
            if side in s.positions:
                xs.append(s.positions[side][0])
                ys.append(s.positions[side][1])
    things = [o for o in scene.objects if o.name not in ("table", "shelf", "shelf_top",
                                                         "shelf_back")]
    for o in things:
        xs.append(o.pose[0])
        ys.append(o.pose[1])
    svg = _Svg((min(xs) - 0.1, max(xs) + 0.1), (min(ys) - 0.1, max(ys) + 0.1),
               "%s hand paths, top view (%s)" % (side, scene.name), "world x (m)",
               "world y (m)", equal=True)
    for o in things:
        fx, fy = _footprint(o)
        svg.polygon(fx, fy, _hex(o.color), o.name)
    first = True
    for label, metrics in runs.items():
        refs = [s.references[side] for s in metrics.samples if side in s.references]
        if first and refs:
            svg.line([r[0] for r in refs], [r[1] for r in refs], "#555", "operator reference",
                     dash="3,3")
            first = False
        pos = [s.positions[side] for s in metrics.samples if side in s.positions]
        svg.line([p[0] for p in pos], [p[1] for p in pos], COLORS.get(label, "#2ca02c"), label)
    return svg.save(path)


def write_report(out_dir: Path, scene: Scene, runs: Dict[str, RunMetrics],
                 results: Dict[str, Dict[str, Any]], images: Dict[str, np.ndarray]) -> Path:
    """Write the report files into ``out_dir``; returns the index.html path."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    clearance_plot(out_dir / "clearance.svg", runs)
    paths_plot(out_dir / "paths.svg", scene, runs)
    for name, img in images.items():
        write_png(out_dir / ("%s.png" % name), img)
    (out_dir / "results.json").write_text(json.dumps(results, indent=2, default=str))
    rows = "".join(
        "<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
        % (label, r.get("controller"), r.get("collided"), r.get("contacts"),
           r.get("min_clearance_m"), r.get("tracking_rmse_m")) for label, r in results.items())
    imgs = "".join('<img src="%s.png" alt="%s"/> ' % (n, n) for n in images)
    html = ("<html><head><title>replay %s</title></head><body><h1>replay: %s</h1>"
            "<table border=1><tr><th>run</th><th>controller</th><th>collided</th><th>contacts"
            "</th><th>min clearance (m)</th><th>tracking RMSE (m)</th></tr>%s</table>"
            "<p>speech: %s</p><img src=\"clearance.svg\"/><img src=\"paths.svg\"/><br/>%s"
            "</body></html>" % (scene.name, scene.name, rows,
                                "; ".join(s.text or str(s.wav) for s in scene.speech), imgs))
    index = out_dir / "index.html"
    index.write_text(html)
    return index


def overview_image(twin: Any, width: int = 480, height: int = 360) -> np.ndarray:
    """An RGB render of the whole scene from above and in front of the robot."""
    p = twin.p
    x, y, _ = twin.base
    view = p.computeViewMatrixFromYawPitchRoll(cameraTargetPosition=[x + 0.45, y, 0.8],
                                               distance=1.8, yaw=60, pitch=-35, roll=0,
                                               upAxisIndex=2)
    proj = p.computeProjectionMatrixFOV(fov=50, aspect=width / float(height), nearVal=0.05,
                                        farVal=6.0)
    _, _, rgba, _, _ = p.getCameraImage(width, height, viewMatrix=view, projectionMatrix=proj,
                                        renderer=p.ER_TINY_RENDERER,
                                        physicsClientId=twin.client)
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3].copy()
