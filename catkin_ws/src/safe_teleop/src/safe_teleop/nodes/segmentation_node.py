"""segmentation_node: ObstacleCommand phrases -> 3-D object clouds (SegmentedObjectArray).

Subscribes (topics are private parameters, defaults for TIAGo's xtion):

* ``~rgb_topic`` /xtion/rgb/image_raw (sensor_msgs/Image) and ``~cloud_topic``
  /xtion/depth_registered/points (registered, organized PointCloud2), synchronized with
  message_filters; or, with ``~input: depth`` (or ``auto`` when no cloud arrives),
  ``~depth_topic`` /xtion/depth_registered/image_raw (32FC1 m or 16UC1 mm) +
  ``~camera_info_topic`` /xtion/depth_registered/camera_info;
* pixels backend (the default: no weights): the known objects, so that a phrase naming one
  ("tea", as the parser outputs it) is read as its description ("brown tea box"): ``~objects``
  (list of {name, description[, shape, color]}) or else the global ``/safe_teleop/objects``
  (what sim_node and command_node use), read at every command;
* oracle backend only (the pybullet twin): ``~segmentation_topic`` /sim/segmentation
  (sensor_msgs/Image 32SC1, pybullet body id per pixel, -1 background, same stamp and size as
  the RGB image) and the object table from ``~objects`` (list of {id, name, description}) or
  ``~objects_topic`` /sim/objects (std_msgs/String, latched, the same list as JSON);
* ``~command_topic`` /safe_teleop/obstacle_command (safe_teleop_msgs/ObstacleCommand): each
  command with ``enable`` phrases is grounded in the latest synchronized frame.

Publishes ``~output_topic`` /safe_teleop/segmented_objects (safe_teleop_msgs/SegmentedObjectArray:
best detection per phrase, its points in the camera frame, ``not_found``; with pixels, a
phrase several segments may mean is grounded as every one of them, ids ``id``, ``id#2``, ...:
an enable must not leave the named object out; mesher_node removes them with ``id``) and
``~status``
(std_msgs/String, one JSON object per command: backend, found, not_found, reasons (phrase ->
why it was not grounded: nothing fits, two objects fit alike, ...), seconds, error). A phrase
not grounded is also a warning on the log; it never becomes an object.

Callbacks only store messages; loading the models, warming up and grounding run in one worker
thread. Bad input (no frame yet, malformed messages, empty phrases) is logged and reported on
~status and as ``not_found``; the node keeps running.
"""

import json
import queue
import threading
import time
import traceback
from typing import Any, Dict, List, Optional

import message_filters
import rospy
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from std_msgs.msg import String

from safe_teleop.errors import BadInput
from safe_teleop.grounding import (
    GroundingParams,
    ground,
    make_backend,
    objects_from_config,
    ros_codec,
)
from safe_teleop.grounding import phrases as phrase_utils
from safe_teleop.grounding.projection import CameraIntrinsics, cloud_from_depth
from safe_teleop.grounding.types import obstacle_key
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObject, SegmentedObjectArray

DEFAULTS: Dict[str, Any] = {
    "rgb_topic": "/xtion/rgb/image_raw",
    "cloud_topic": "/xtion/depth_registered/points",
    "depth_topic": "/xtion/depth_registered/image_raw",
    "camera_info_topic": "/xtion/depth_registered/camera_info",
    "input": "auto",                 # cloud | depth | auto
    "segmentation_topic": "/sim/segmentation",
    "objects_topic": "/sim/objects",
    "objects": None,
    "command_topic": "/safe_teleop/obstacle_command",
    "output_topic": "/safe_teleop/segmented_objects",
    "sync_slop_s": 0.05,
    "sync_queue": 10,
    "max_frame_age_s": 5.0,
}


def object_id(phrase: str) -> str:
    """CollisionObject id of a grounded phrase: ``"the Red box"`` -> ``"the_red_box"``."""
    return phrase_utils.normalize(phrase).replace(" ", "_")


class SegmentationNode:
    """The node's state; see the module docstring."""

    def __init__(self) -> None:
        cfg = dict(DEFAULTS)
        private = rospy.get_param("~", {}) or {}
        grounding_cfg = dict(private.pop("grounding", {}) or {})
        unknown = sorted(set(private) - set(DEFAULTS))
        if unknown:
            raise BadInput("unknown parameter(s) %s" % ", ".join("~" + k for k in unknown))
        cfg.update(private)
        if cfg["input"] not in ("cloud", "depth", "auto"):
            raise BadInput("~input must be cloud, depth or auto, got %r" % cfg["input"])
        self.cfg = cfg
        self.params = GroundingParams.from_dict(grounding_cfg)
        self.oracle = self.params.backend == "oracle"
        self.lock = threading.Lock()
        self.frames: Dict[str, Optional[Dict[str, Any]]] = {"cloud": None, "depth": None}
        self.objects: Optional[List[Any]] = None
        if cfg["objects"] and self.oracle:
            raw = cfg["objects"]
            self.objects = objects_from_config(json.loads(raw) if isinstance(raw, str) else raw)
        self.commands: "queue.Queue[ObstacleCommand]" = queue.Queue(maxsize=20)
        self.backend: Any = None
        self.failed = False     # the backend could not load: the process exits non-zero

        self.pub = rospy.Publisher(cfg["output_topic"], SegmentedObjectArray, queue_size=5)
        self.status_pub = rospy.Publisher("~status", String, queue_size=10, latch=True)
        self._subscribe()
        rospy.Subscriber(cfg["command_topic"], ObstacleCommand, self._on_command, queue_size=10)
        self.worker = threading.Thread(target=self._work, name="grounding", daemon=True)
        self.worker.start()

    # -- subscriptions (callbacks only store) ------------------------------------------------
    def _subscribe(self) -> None:
        cfg = self.cfg
        slop, q = float(cfg["sync_slop_s"]), int(cfg["sync_queue"])
        extra = []
        if self.oracle:
            extra = [message_filters.Subscriber(cfg["segmentation_topic"], Image)]
            if self.objects is None:
                rospy.Subscriber(cfg["objects_topic"], String, self._on_objects, queue_size=1)
        self.syncs = []
        if cfg["input"] in ("cloud", "auto"):
            subs = [message_filters.Subscriber(cfg["rgb_topic"], Image),
                    message_filters.Subscriber(cfg["cloud_topic"], PointCloud2)] + extra
            sync = message_filters.ApproximateTimeSynchronizer(subs, q, slop)
            sync.registerCallback(self._on_cloud_frame)
            self.syncs.append(sync)
        if cfg["input"] in ("depth", "auto"):
            seg = [message_filters.Subscriber(cfg["segmentation_topic"], Image)] \
                if self.oracle else []
            subs = [message_filters.Subscriber(cfg["rgb_topic"], Image),
                    message_filters.Subscriber(cfg["depth_topic"], Image),
                    message_filters.Subscriber(cfg["camera_info_topic"], CameraInfo)] + seg
            sync = message_filters.ApproximateTimeSynchronizer(subs, q, slop)
            sync.registerCallback(self._on_depth_frame)
            self.syncs.append(sync)

    def _on_cloud_frame(self, rgb: Image, cloud: PointCloud2, seg: Optional[Image] = None) -> None:
        with self.lock:
            self.frames["cloud"] = {"rgb": rgb, "cloud": cloud, "seg": seg,
                                    "stamp": rgb.header.stamp}

    def _on_depth_frame(self, rgb: Image, depth: Image, info: CameraInfo,
                        seg: Optional[Image] = None) -> None:
        with self.lock:
            self.frames["depth"] = {"rgb": rgb, "depth": depth, "info": info, "seg": seg,
                                    "stamp": rgb.header.stamp}

    def _on_objects(self, msg: String) -> None:
        try:
            table = objects_from_config(json.loads(msg.data))
        except (ValueError, BadInput) as exc:
            rospy.logerr("segmentation_node: bad object table on %s: %s (kept the last one)",
                         self.cfg["objects_topic"], exc)
            return
        with self.lock:
            self.objects = table

    def _on_command(self, msg: ObstacleCommand) -> None:
        if not msg.enable:
            return
        try:
            self.commands.put_nowait(msg)
        except queue.Full:
            rospy.logerr("segmentation_node: command queue full, dropped %s", list(msg.enable))

    # -- worker ------------------------------------------------------------------------------
    def _latest_frame(self) -> Dict[str, Any]:
        with self.lock:
            candidates = [f for f in (self.frames["cloud"], self.frames["depth"]) if f]
            objects = self.objects
        if self.params.backend == "pixels":
            objects = self._known_objects()
        if not candidates:
            raise BadInput("no synchronized camera frame yet (%s + %s%s)" % (
                self.cfg["rgb_topic"], self.cfg["cloud_topic"] if self.cfg["input"] != "depth"
                else self.cfg["depth_topic"] + " + " + self.cfg["camera_info_topic"],
                " + " + self.cfg["segmentation_topic"] if self.oracle else ""))
        frame = dict(max(candidates, key=lambda f: f["stamp"].to_sec()))
        frame["objects"] = objects
        max_age = float(self.cfg["max_frame_age_s"])
        age = (rospy.Time.now() - frame["stamp"]).to_sec()
        if max_age > 0 and age > max_age:
            raise BadInput("the latest camera frame is %.1f s old (> ~max_frame_age_s %.1f s)"
                           % (age, max_age))
        return frame

    def _known_objects(self) -> List[Any]:
        """pixels: ~objects, else /safe_teleop/objects (dict entries with a name; others and
        a bad parameter are ignored with a warning)."""
        spec = self.cfg["objects"]
        if isinstance(spec, str):
            try:
                spec = json.loads(spec)
            except ValueError:
                spec = None
        if not spec:
            try:
                spec = rospy.get_param("/safe_teleop/objects", [])
            except (KeyError, OSError) as exc:
                rospy.logwarn("segmentation_node: /safe_teleop/objects unreadable: %s", exc)
                spec = []
        if not isinstance(spec, (list, tuple)):
            rospy.logwarn_throttle(30.0, "segmentation_node: known objects must be a list, "
                                   "got %s (ignored)" % type(spec).__name__)
            return []
        return [o for o in spec if isinstance(o, dict) and o.get("name")]

    def _decode(self, frame: Dict[str, Any]):
        rgb = ros_codec.image_to_rgb(frame["rgb"])
        if "cloud" in frame:
            cloud = ros_codec.cloud_to_organized(frame["cloud"])
            frame_id = frame["cloud"].header.frame_id or frame["rgb"].header.frame_id
        else:
            info, depth_msg = frame["info"], frame["depth"]
            K = CameraIntrinsics.from_camera_info(info.K, info.width, info.height)
            scale = 0.001 if depth_msg.encoding in ("16UC1", "mono16") else 1.0
            cloud = cloud_from_depth(ros_codec.image_to_array(depth_msg), K, depth_scale=scale)
            frame_id = depth_msg.header.frame_id or info.header.frame_id
        seg = ros_codec.image_to_array(frame["seg"]) if frame.get("seg") is not None else None
        return rgb, cloud, seg, frame_id

    def _work(self) -> None:
        try:
            rospy.loginfo("segmentation_node: loading the %s backend%s", self.params.backend,
                          " (simulation oracle: the renderer's segmentation, not perception)"
                          if self.oracle else "")
            self.backend = make_backend(self.params)
            rospy.loginfo("segmentation_node: %s backend ready (%.1f s%s)", self.params.backend,
                          getattr(self.backend, "load_seconds", 0.0),
                          ", device %s" % self.backend.device if hasattr(self.backend, "device")
                          else "")
        except BadInput as exc:
            rospy.logfatal("segmentation_node: cannot load the %s backend: %s",
                           self.params.backend, exc)
            self._status({"backend": self.params.backend, "error": str(exc)})
            self.failed = True
            rospy.signal_shutdown("grounding backend unavailable")
            return
        while not rospy.is_shutdown():
            try:
                cmd = self.commands.get(timeout=0.2)
            except queue.Empty:
                continue
            self._handle(cmd)

    def _handle(self, cmd: ObstacleCommand) -> None:
        phrases = list(cmd.enable)
        out = SegmentedObjectArray()
        out.header.stamp = rospy.Time.now()
        status: Dict[str, Any] = {"backend": self.params.backend, "phrases": phrases}
        t0 = time.perf_counter()
        try:
            frame = self._latest_frame()
            rgb, cloud, seg, frame_id = self._decode(frame)
            out.header.stamp, out.header.frame_id = frame["stamp"], frame_id
            # the command's enable list: a phrase several segments may be grounds every one
            # of them (pixels), each its own obstacle id (id, id#2, ...): obstacles only grow
            result = ground(rgb, cloud, phrases, self.backend, segmentation=seg,
                            objects=frame["objects"], min_points=self.params.min_points,
                            intent="enable")
        except BadInput as exc:
            out.not_found = phrases
            status.update(error=str(exc), not_found=phrases)
            rospy.logwarn("segmentation_node: %s: %s", phrases, exc)
        except Exception as exc:  # a bug or a model failure must not kill the node
            out.not_found = phrases
            status.update(error="%s: %s" % (type(exc).__name__, exc), not_found=phrases)
            rospy.logerr("segmentation_node: grounding %s failed:\n%s", phrases,
                         traceback.format_exc())
        else:
            for det in result.detections:
                obj = SegmentedObject()
                obj.header = out.header
                obj.id = obstacle_key(object_id(det.phrase), det.candidate)
                obj.phrase = det.phrase
                obj.score = float(det.score)
                obj.cloud = xyz_to_cloud(det.points, out.header)
                out.objects.append(obj)
            out.not_found = list(result.not_found)
            reasons = {p: next((n for n in result.notes if n.startswith(repr(p) + ":")),
                               "no detection above the thresholds") for p in result.not_found}
            status.update(found=[{"phrase": d.phrase, "score": d.score, "label": d.label,
                                  "points": int(d.points.shape[0])} for d in result.detections],
                          not_found=result.not_found, reasons=reasons, notes=result.notes,
                          frame_id=frame_id)
            rospy.loginfo("segmentation_node [%s%s]: found %s, not found %s (%.0f ms)",
                          result.backend, ": simulation oracle, not perception" if self.oracle
                          else "", [d.phrase for d in result.detections], result.not_found,
                          result.seconds * 1e3)
            for why in reasons.values():
                rospy.logwarn("segmentation_node [%s]: NOT grounded, no obstacle made: %s",
                              result.backend, why)
            # an ambiguous phrase of an enable grounds every candidate (pixels): the operator
            # is told that several obstacles stand for one phrase, and why
            ambiguous = {p: n for p in phrases for n in result.notes
                         if n.startswith(repr(p) + ": ambiguous, so every one")}
            if ambiguous:
                status["ambiguous"] = ambiguous
            for why in ambiguous.values():
                rospy.logwarn("segmentation_node [%s]: AMBIGUOUS, every candidate is an "
                              "obstacle: %s", result.backend, why)
        status["seconds"] = time.perf_counter() - t0
        self.pub.publish(out)
        self._status(status)

    def _status(self, status: Dict[str, Any]) -> None:
        self.status_pub.publish(String(data=json.dumps(status)))


def main() -> None:
    rospy.init_node("segmentation_node")
    try:
        node = SegmentationNode()
    except BadInput as exc:
        rospy.logfatal("segmentation_node: %s", exc)
        raise SystemExit(2) from exc
    rospy.spin()
    if node.failed:
        raise SystemExit(2)


if __name__ == "__main__":
    main()
