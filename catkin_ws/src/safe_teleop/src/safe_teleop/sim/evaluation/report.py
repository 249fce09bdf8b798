"""Replay reports: matplotlib figures (PNG and SVG), PNG renders and a self-contained index.

``write_report(dir, scene, runs, results, images)`` writes into ``dir``:

* ``clearance.{png,svg}``: robot-obstacle clearance (m) over time (s), one curve per run (with
  and without avoidance), with the contact line at 0 m and the controller's safety distances
  d_s (``config/bridge.yaml``: ``controller.d_safety_m`` and ``node.obstacle_d_safety_m``);
* ``paths.{png,svg}``: top view (world x-y, m, equal scale) of the working hand's reference and
  actual paths per run, over the objects' footprints;
* ``tracking.{png,svg}``: per arm, the position tracking error |p_frame - p_ref| (m) over time;
* ``status.{png,svg}``: the controller's status over time, one row per run (runs without a
  controller report, e.g. the live graph, say so);
* ``scene.png``: an overview render of the scene at the start, ``head_camera.png``: the head
  camera's view at the start, ``closest_approach_<run>.png``: the robot at each run's closest
  approach to an obstacle (inside it when the run collided);
* ``results.json`` (every run's JSON) and ``index.html``: one file that opens by itself in a
  browser (the PNGs are embedded; the SVGs beside it are linked).

Plots use matplotlib's Agg backend (no display needed).
"""

import base64
import html
import json
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.sim.evaluation.metrics import SIDES, RunMetrics
from safe_teleop.sim.scenes.scene import Scene

COLORS = {"with avoidance": "#1f77b4", "without avoidance": "#d62728"}
OTHER_COLORS = ("#2ca02c", "#9467bd", "#8c564b", "#e377c2")
STRUCTURE = ("table", "shelf", "shelf_top", "shelf_back")  # drawn as background, not labelled


def _pyplot() -> Any:
    """matplotlib.pyplot on the Agg backend, text kept as text in the SVGs."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    matplotlib.rcParams["svg.fonttype"] = "none"
    import matplotlib.pyplot as plt

    return plt


def _color(label: str, i: int) -> str:
    return COLORS.get(label, OTHER_COLORS[i % len(OTHER_COLORS)])


def _save(fig: Any, out_dir: Path, stem: str) -> Path:
    """Save ``fig`` as ``stem.png`` (100 dpi) and ``stem.svg``; returns the PNG path."""
    plt = _pyplot()
    png = Path(out_dir) / ("%s.png" % stem)
    fig.savefig(png, dpi=100)
    fig.savefig(Path(out_dir) / ("%s.svg" % stem))
    plt.close(fig)
    return png


def write_png(path: Path, rgb: np.ndarray) -> Path:
    """Write an HxWx3 uint8 image as PNG (matplotlib's image writer)."""
    _pyplot()
    import matplotlib.image

    matplotlib.image.imsave(str(path), np.ascontiguousarray(rgb, dtype=np.uint8), format="png")
    return Path(path)


def safety_distances() -> Dict[str, float]:
    """The controller's safety distances d_s (m) by label, from config/bridge.yaml.

    ``{"d_s": controller.d_safety_m, "d_s <id>": each node.obstacle_d_safety_m entry}``; empty
    when the file cannot be read (the plot then shows the contact line only).
    """
    from safe_teleop import controller
    from safe_teleop.errors import BadInput

    try:
        data = controller._read_yaml(controller.BRIDGE_YAML) or {}
        out = {"d_s": float((data.get("controller") or {})["d_safety_m"])}
        for name, value in controller.obstacle_d_safety().items():
            out["d_s %s" % name] = value
    except (BadInput, KeyError, TypeError, ValueError):
        return {}
    return out


def clearance_plot(out_dir: Path, runs: Dict[str, RunMetrics],
                   d_safety: Optional[Dict[str, float]] = None) -> Path:
    """Clearance (m) over time (s) per run, the contact line (0 m) and the d_s lines."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for i, (label, metrics) in enumerate(runs.items()):
        ax.plot([s.t for s in metrics.samples], [s.clearance_m for s in metrics.samples],
                color=_color(label, i), linewidth=1.5, label=label)
    ax.axhline(0.0, color="black", linewidth=1.2, label="contact (0 m)")
    styles = ("--", ":", "-.")
    for i, (name, value) in enumerate(sorted((d_safety or {}).items())):
        ax.axhline(value, color="0.4", linewidth=1.0, linestyle=styles[i % len(styles)],
                   label="%s = %.3g m" % (name, value))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("clearance (m)")
    ax.set_title("robot-obstacle clearance")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    return _save(fig, out_dir, "clearance")


def _footprint(obj: Any) -> np.ndarray:
    """The object's footprint in the world x-y plane (N x 2, m)."""
    from scipy.spatial.transform import Rotation

    R = Rotation.from_quat(np.asarray(obj.pose[3:], dtype=float)).as_matrix()  # x y z w
    c = np.asarray(obj.pose[:3], dtype=float)
    if obj.shape == "box":
        hx, hy = obj.size[0] / 2, obj.size[1] / 2
        local = np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]])
    else:
        r = obj.size[0]
        a = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        local = np.stack([r * np.cos(a), r * np.sin(a), 0 * a], axis=1)
    return (local @ R.T + c)[:, :2]


def paths_plot(out_dir: Path, scene: Scene, runs: Dict[str, RunMetrics]) -> Path:
    """Top view of the working hand's reference and actual paths over the objects."""
    plt = _pyplot()
    from matplotlib.patches import Polygon

    side = scene.task.arm
    fig, ax = plt.subplots(figsize=(7, 6))
    points: List[Sequence[float]] = []
    for o in scene.objects:
        fp = _footprint(o)
        structure = o.name in STRUCTURE
        ax.add_patch(Polygon(fp, closed=True, facecolor=tuple(o.color[:3]),
                             alpha=0.15 if structure else 0.6, edgecolor="0.3",
                             linewidth=0.5, zorder=1))
        if not structure:
            points.extend(fp)
            ax.annotate(o.name, fp.mean(axis=0), ha="center", va="center", fontsize=8, zorder=4)
    first = True
    for i, (label, metrics) in enumerate(runs.items()):
        refs = np.array([s.references[side] for s in metrics.samples if side in s.references])
        if first and len(refs):
            ax.plot(refs[:, 0], refs[:, 1], color="0.35", linestyle="--", linewidth=1.2,
                    label="operator reference", zorder=2)
            points.extend(refs[:, :2])
            first = False
        pos = np.array([s.positions[side] for s in metrics.samples if side in s.positions])
        if len(pos):
            ax.plot(pos[:, 0], pos[:, 1], color=_color(label, i), linewidth=1.5, label=label,
                    zorder=3)
            points.extend(pos[:, :2])
    if points:
        pts = np.asarray(points, dtype=float)
        lo, hi = pts.min(axis=0) - 0.1, pts.max(axis=0) + 0.1
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("world x (m)")
    ax.set_ylabel("world y (m)")
    ax.set_title("%s hand paths, top view (%s)" % (side, scene.name))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    return _save(fig, out_dir, "paths")


def tracking_plot(out_dir: Path, runs: Dict[str, RunMetrics]) -> Path:
    """Per arm (one panel each), the tracking error |p_frame - p_ref| (m) over time (s)."""
    plt = _pyplot()
    fig, axes = plt.subplots(len(SIDES), 1, figsize=(8, 5.5), sharex=True)
    for ax, side in zip(axes, SIDES):
        drawn = False
        for i, (label, metrics) in enumerate(runs.items()):
            pts = [(s.t, s.tracking_error_m[side]) for s in metrics.samples
                   if side in s.tracking_error_m]
            if pts:
                t, e = zip(*pts)
                ax.plot(t, e, color=_color(label, i), linewidth=1.2, label=label)
                drawn = True
        if not drawn:
            ax.text(0.5, 0.5, "%s arm not engaged" % side, transform=ax.transAxes,
                    ha="center", va="center", color="0.4")
        else:
            ax.legend(loc="upper right", fontsize=8)
        ax.set_ylabel("%s error (m)" % side)
        ax.grid(True, alpha=0.3)
    axes[0].set_title("position tracking error per arm (engaged instants)")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    return _save(fig, out_dir, "tracking")


def _segments(samples: Sequence[Any]) -> List[Tuple[str, float, float]]:
    """Runs of equal status as (status, t_start, t_end) (s); samples without one are gaps."""
    out: List[Tuple[str, float, float]] = []
    for k, s in enumerate(samples):
        status = getattr(s, "status", None)
        t1 = samples[k + 1].t if k + 1 < len(samples) else s.t
        if status is None:
            continue
        if out and out[-1][0] == status and abs(out[-1][2] - s.t) < 1e-9:
            out[-1] = (status, out[-1][1], t1)
        else:
            out.append((status, s.t, t1))
    return out


def status_plot(out_dir: Path, runs: Dict[str, RunMetrics]) -> Path:
    """The controller status over time (s): one row per run, one colour per status."""
    plt = _pyplot()
    from matplotlib.patches import Patch

    names: List[str] = []
    for metrics in runs.values():
        for s in metrics.samples:
            status = getattr(s, "status", None)
            if status is not None and status not in names:
                names.append(status)
    others = iter(("#d62728", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"))
    fixed = {"ok": "#2ca02c", "idle": "#bbbbbb"}
    colors = {n: fixed.get(n) or next(others, "#7f7f7f") for n in names}
    fig, ax = plt.subplots(figsize=(8, 1.4 + 0.6 * max(len(runs), 1)))
    labels = list(runs)
    for row, label in enumerate(labels):
        samples = runs[label].samples
        if not any(getattr(s, "status", None) is not None for s in samples):
            ax.text(0.0, row, "  no controller status recorded", va="center", fontsize=9,
                    color="0.4")
            continue
        for status, t0, t1 in _segments(samples):
            ax.broken_barh([(t0, max(t1 - t0, 1e-3))], (row - 0.35, 0.7),
                           facecolors=colors[status], edgecolor="none")
    ax.set_yticks(range(len(labels)))
    ax.set_yticklabels(labels)
    ax.set_ylim(-0.6, len(labels) - 0.4)
    ax.invert_yaxis()
    t_max = max((s.t for m in runs.values() for s in m.samples), default=1.0)
    ax.set_xlim(0.0, max(t_max, 1e-3))
    ax.set_xlabel("time (s)")
    ax.set_title("controller status")
    if names:
        ax.legend(handles=[Patch(color=colors[n], label=n) for n in names], loc="center left",
                  bbox_to_anchor=(1.01, 0.5), fontsize=8, frameon=False)
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    return _save(fig, out_dir, "status")


def _data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def write_report(out_dir: Path, scene: Scene, runs: Dict[str, RunMetrics],
                 results: Dict[str, Dict[str, Any]], images: Dict[str, np.ndarray],
                 d_safety: Optional[Dict[str, float]] = None) -> Path:
    """Write the report files into ``out_dir``; returns the index.html path.

    ``d_safety``: the safety distances (label -> m) drawn on the clearance plot; None reads them
    from config/bridge.yaml (``safety_distances``).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    figures: List[Tuple[str, Path]] = [
        ("clearance", clearance_plot(out_dir, runs,
                                     safety_distances() if d_safety is None else d_safety)),
        ("paths", paths_plot(out_dir, scene, runs)),
        ("tracking", tracking_plot(out_dir, runs)),
        ("status", status_plot(out_dir, runs)),
    ]
    renders = [(name, write_png(out_dir / ("%s.png" % name), img)) for name, img in images.items()]
    (out_dir / "results.json").write_text(json.dumps(results, indent=2, default=str))
    esc = html.escape
    rows = "".join(
        "<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
        % tuple(esc(str(v)) for v in (label, r.get("controller"), r.get("collided"),
                                      r.get("contacts"), r.get("min_clearance_m"),
                                      r.get("tracking_rmse_m")))
        for label, r in results.items())
    plots = "".join(
        '<figure><a href="%s.svg"><img src="%s" alt="%s"/></a><figcaption>%s '
        '(<a href="%s.svg">SVG</a>)</figcaption></figure>\n'
        % (name, _data_uri(png), name, name, name) for name, png in figures)
    pictures = "".join('<figure><img src="%s" alt="%s"/><figcaption>%s</figcaption></figure>\n'
                       % (_data_uri(png), esc(name), esc(name)) for name, png in renders)
    speech = "; ".join(esc(s.text or str(s.wav)) for s in scene.speech)
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"/>"
            "<title>replay %s</title><style>body{font-family:sans-serif;margin:1em}"
            "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}"
            "figure{display:inline-block;margin:0.5em;vertical-align:top}"
            "img{max-width:100%%}</style></head><body>\n<h1>replay: %s</h1>\n"
            "<table><tr><th>run</th><th>controller</th><th>collided</th><th>contacts</th>"
            "<th>min clearance (m)</th><th>tracking RMSE (m)</th></tr>%s</table>\n"
            "<p>speech: %s</p>\n%s%s<p><a href=\"results.json\">results.json</a></p>"
            "</body></html>\n" % (esc(scene.name), esc(scene.name), rows, speech, plots,
                                  pictures))
    index = out_dir / "index.html"
    index.write_text(page, encoding="utf-8")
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
