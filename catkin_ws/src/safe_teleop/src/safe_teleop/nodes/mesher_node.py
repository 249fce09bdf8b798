"""mesher_node: segmented object clouds -> conservative convex moveit_msgs/CollisionObjects.

Subscribes
  /safe_teleop/segmented_objects  safe_teleop_msgs/SegmentedObjectArray (clouds in the camera
                                  frame; transformed to ~world_frame with tf2)
  /safe_teleop/obstacle_command   safe_teleop_msgs/ObstacleCommand (``disable`` -> REMOVE)
Publishes
  /collision_object               moveit_msgs/CollisionObject (ADD with id = object id, world
                                  frame, one shape_msgs/Mesh; REMOVE on disable; every held
                                  object again each ~resend_period_s)
  /safe_teleop/markers            visualization_msgs/MarkerArray (hull TRIANGLE_LIST + TEXT)
  /safe_teleop/mesher_status      std_msgs/String, one JSON object per event
Serves
  /safe_teleop/get_collision_objects  safe_teleop_msgs/GetCollisionObjects (the held set)
  /safe_teleop/look_again             safe_teleop_msgs/LookAgain: pan the head around a held
                                      obstacle (/head_controller/command), mesh the new views
                                      of /xtion/depth_registered/points near it and fuse them
                                      (pipeline "complete"); markers ns safe_teleop_hull_before
                                      keep the hull from before
With ~pipeline complete and ~fuse_views, a new cloud of a held id whose visible hull lies in
the held hull (the object did not move) is fused with the views held for it.

Callbacks only queue messages; one worker thread meshes them, in arrival order. Bad input
(NaN cloud, noise, unknown frame) is logged and reported on the status topic; the obstacle
set is left as it was. Private parameters: config/mesher.yaml. Guide: docs/meshing.md.

The node only wires topics, parameters, tf and its worker thread: the message conversions are
in safe_teleop.meshing.ros_codec, the cloud decoding in safe_teleop.ros_codecs.pointcloud2.
"""

import json
import queue
import threading
import time
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.meshing import MesherParams, MeshResult, mesh_object
from safe_teleop.meshing.params import PIPELINES
from safe_teleop.meshing.registry import Entry, Registry, entries_to_plain, meshes_from_plain
from safe_teleop.meshing.ros_codec import (
    before_markers,
    delete_markers,
    markers_for,
    mesh_to_collision_object,
    remove_collision_object,
    transform_to_matrix,
)
from safe_teleop.meshing.support_surface import SUPPORT_NAMES
from safe_teleop.ros_codecs.pointcloud2 import cloud_to_xyz

# --- the node ----------------------------------------------------------------------------

class MesherNode:
    """The rospy shell around ``mesh_object`` and the Registry."""

    def __init__(self) -> None:
        import rospy
        import tf2_ros
        from moveit_msgs.msg import CollisionObject
        from std_msgs.msg import String
        from visualization_msgs.msg import MarkerArray

        from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObjectArray
        from safe_teleop_msgs.srv import GetCollisionObjects

        self.rospy = rospy
        self.tf2_ros = tf2_ros
        from safe_teleop.frames import world_frame

        # ~world_frame, else /safe_teleop/world_frame, else world (safe_teleop.frames)
        self.world_frame = world_frame(rospy.get_param)
        self.pipeline = str(rospy.get_param("~pipeline", "complete"))
        if self.pipeline not in PIPELINES:
            raise BadInput("~pipeline must be one of %s, got %r"
                           % (", ".join(PIPELINES), self.pipeline))
        self.resend_period_s = float(rospy.get_param("~resend_period_s", 2.0))
        self.tf_timeout_s = float(rospy.get_param("~tf_timeout_s", 0.5))
        self.marker_alpha = float(rospy.get_param("~marker_alpha", 0.4))
        queue_size = int(rospy.get_param("~queue_size", 8))
        self.params = MesherParams.from_dict(rospy.get_param("~mesher", {}))
        self.registry = Registry()
        # views of each held object (pipeline "complete"), fused into its hull
        self.views: Dict[str, List[Any]] = {}
        self.views_lock = threading.Lock()
        self.fuse_views = bool(rospy.get_param("~fuse_views", True))
        self.look_pan_rad = float(rospy.get_param("~look_again_pan_rad", 0.3))
        self.look_margin_m = float(rospy.get_param("~look_again_margin_m", 0.05))
        self.look_timeout_s = float(rospy.get_param("~look_again_timeout_s", 6.0))
        self.head_topic = str(rospy.get_param("~head_topic", "/head_controller/command"))
        self.camera_topic = str(rospy.get_param("~camera_topic",
                                                "/xtion/depth_registered/points"))
        self.look_lock = threading.Lock()
        # The held set lives on the parameter server too (~held), so that a restarted mesher
        # (crash, respawn) still holds, re-sends and can remove what it meshed before.
        self.persist = bool(rospy.get_param("~persist", True))
        if self.persist:
            self._restore()
        self.queue: "queue.Queue[Tuple[str, Any]]" = queue.Queue(maxsize=max(1, queue_size))
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.pub_objects = rospy.Publisher("/collision_object", CollisionObject, queue_size=100)
        self.pub_markers = rospy.Publisher("/safe_teleop/markers", MarkerArray, queue_size=10)
        self.pub_status = rospy.Publisher("/safe_teleop/mesher_status", String, queue_size=20)
        self._String = String
        self._MarkerArray = MarkerArray
        self._stop = threading.Event()
        self.worker = threading.Thread(target=self._work, name="mesher_worker", daemon=True)
        self.worker.start()
        self.srv = rospy.Service("/safe_teleop/get_collision_objects", GetCollisionObjects,
                                 self._on_get)
        from trajectory_msgs.msg import JointTrajectory

        from safe_teleop_msgs.srv import LookAgain

        self.pub_head = rospy.Publisher(self.head_topic, JointTrajectory, queue_size=2)
        self.look_srv = rospy.Service("/safe_teleop/look_again", LookAgain, self._on_look_again)
        self.sub_objects = rospy.Subscriber("/safe_teleop/segmented_objects",
                                            SegmentedObjectArray, self._enqueue("objects"),
                                            queue_size=4, buff_size=1 << 26)
        self.sub_command = rospy.Subscriber("/safe_teleop/obstacle_command", ObstacleCommand,
                                            self._enqueue("command"), queue_size=10)
        self.timer = None
        if self.resend_period_s > 0:
            self.timer = rospy.Timer(rospy.Duration(self.resend_period_s), self._resend)
        rospy.on_shutdown(self._stop.set)
        rospy.loginfo("mesher_node: pipeline %s, world frame %s, re-send every %.1f s",
                      self.pipeline, self.world_frame, self.resend_period_s)

    # callbacks: queue only
    def _enqueue(self, kind: str):
        def callback(msg) -> None:
            try:
                self.queue.put_nowait((kind, msg))
            except queue.Full:
                try:
                    dropped = self.queue.get_nowait()
                    self._status({"event": "dropped", "kind": dropped[0],
                                  "reason": "worker busy: queue full"})
                except queue.Empty:
                    pass
                self.queue.put_nowait((kind, msg))
        return callback

    def _work(self) -> None:
        while not self._stop.is_set():
            try:
                kind, msg = self.queue.get(timeout=0.2)
            except queue.Empty:
                continue
            try:
                if kind == "objects":
                    self._handle_objects(msg)
                else:
                    self._handle_command(msg)
            except Exception as exc:  # never let the worker die
                self.rospy.logerr("mesher_node: %s failed: %s: %s", kind, type(exc).__name__,
                                  exc)
                self._status({"event": "error", "kind": kind, "reason": str(exc)})

    def _restore(self) -> None:
        saved = self.rospy.get_param("~held", None)
        if not saved:
            return
        try:
            meshes = meshes_from_plain(saved)
        except BadInput as exc:
            self.rospy.logerr("mesher_node: saved obstacle set ignored: %s", exc)
            return
        for object_id, mesh in sorted(meshes.items()):
            self.registry.put(object_id, mesh)
        self.rospy.loginfo("mesher_node: restored %d obstacle(s) from ~held: %s", len(meshes),
                           ", ".join(sorted(meshes)))

    def _save(self) -> None:
        if self.persist:
            self.rospy.set_param("~held", entries_to_plain(self.registry.snapshot()))

    def _status(self, event: Dict[str, Any]) -> None:
        self.pub_status.publish(self._String(data=json.dumps(event)))

    def _lookup(self, frame: str, stamp) -> np.ndarray:
        rospy, tf2_ros = self.rospy, self.tf2_ros
        if not frame:
            raise BadInput("cloud has no frame_id")
        if frame == self.world_frame:
            return np.eye(4)
        timeout = rospy.Duration(self.tf_timeout_s)
        try:
            t = self.tf_buffer.lookup_transform(self.world_frame, frame, stamp, timeout)
        except tf2_ros.ExtrapolationException:
            try:
                t = self.tf_buffer.lookup_transform(self.world_frame, frame, rospy.Time(0),
                                                    timeout)
            except tf2_ros.TransformException as exc:
                raise BadInput("no transform %s -> %s: %s"
                               % (frame, self.world_frame, exc)) from None
        except tf2_ros.TransformException as exc:
            raise BadInput("no transform %s -> %s: %s" % (frame, self.world_frame, exc)) from None
        return transform_to_matrix(t.transform)

    def _handle_objects(self, msg) -> None:
        for obj in msg.objects:
            object_id = obj.id or obj.phrase
            t0 = time.perf_counter()
            if object_id in SUPPORT_NAMES:  # the table is support_surface_node's slab
                self._status({"event": "skipped", "id": object_id,
                              "reason": "the support surface (support_surface_node)"})
                continue
            try:
                if not object_id:
                    raise BadInput("segmented object has neither id nor phrase")
                points = cloud_to_xyz(obj.cloud)
                frame = obj.cloud.header.frame_id or obj.header.frame_id or msg.header.frame_id
                T = self._lookup(frame, obj.cloud.header.stamp)
                pipeline = self.pipeline
                if pipeline == "complete" and frame == self.world_frame:
                    # no camera pose: the completion cannot follow the camera rays
                    pipeline = "fast"
                    self.rospy.logwarn_throttle(
                        10.0, "mesher_node: %r arrived in the world frame, camera pose "
                        "unknown: meshed with the fast path (visible side only)" % object_id)
                result = mesh_object(points, T, self.params, pipeline=pipeline)
                result = self._fuse_new_view(object_id, result)
            except BadInput as exc:
                self.rospy.logwarn("mesher_node: %r rejected, obstacle set kept: %s",
                                   object_id, exc)
                self._status({"event": "rejected", "id": object_id, "reason": str(exc)})
                continue
            except Exception as exc:  # a bug must not cost the other objects or the set
                self.rospy.logerr("mesher_node: %r failed, obstacle set kept: %s: %s",
                                  object_id, type(exc).__name__, exc)
                self._status({"event": "error", "id": object_id, "reason": str(exc)})
                continue
            entry = self.registry.put(object_id, result)
            self._save()
            self._publish_add(entry)
            s = result.stats
            self.rospy.loginfo("mesher_node: %r: %d points -> %d triangles, %.4f m^3, %.1f ms%s",
                               object_id, s["counts"]["input"], s["triangles"], s["volume_m3"],
                               1e3 * s["seconds"], " (fallback: %s)" % s["fallback_reason"]
                               if s["fallback"] else "")
            self._status({"event": "added", "id": object_id, "triangles": s["triangles"],
                          "volume_m3": s["volume_m3"], "seconds": s["seconds"],
                          "wall_seconds": time.perf_counter() - t0, "fallback": s["fallback"],
                          "fallback_reason": s["fallback_reason"],
                          "pipeline": s.get("pipeline", self.pipeline),
                          "views": int(s.get("views", 1))})

    def _handle_command(self, msg) -> None:
        from safe_teleop.grounding.types import keys_of

        # a name's further candidates (``name#2``, ...: segmentation_node grounds every
        # segment an ambiguous enable may mean) go with it
        names = [k for n in msg.disable
                 for k in [n] + [c for c in keys_of(n, self.registry.ids()) if c != n]]
        for name in names:
            entry = self.registry.remove(name)
            with self.views_lock:
                self.views.pop(name, None)
            if entry is None:
                # Still tell the bridge: it may hold an object this mesher no longer knows
                # (the bridge ignores a REMOVE of an id it does not hold).
                self.pub_objects.publish(remove_collision_object(name, self.world_frame,
                                                                 self.rospy.Time.now()))
                self._status({"event": "not_held", "id": name})
                continue
            self._save()
            self.pub_objects.publish(remove_collision_object(name, self.world_frame,
                                                             self.rospy.Time.now()))
            self.pub_markers.publish(self._MarkerArray(
                markers=delete_markers(entry, self.world_frame)))
            self.rospy.loginfo("mesher_node: %r removed", name)
            self._status({"event": "removed", "id": name})

    # --- several views ----------------------------------------------------------------
    def _fuse_new_view(self, object_id: str, result: MeshResult) -> MeshResult:
        """Fuse a new view (pipeline "complete") with the views held for ``object_id`` when
        it shows the same, unmoved object; else it starts a new view list. Other pipelines
        (no view) replace the hull as before."""
        from safe_teleop.meshing.fusion import fuse, overlap

        if result.view is None:
            with self.views_lock:
                self.views.pop(object_id, None)
            return result
        with self.views_lock:
            held = self.views.get(object_id, [])
            entry = self.registry.get(object_id)
            if (self.fuse_views and held and entry is not None
                    and overlap(entry.mesh.vertices_world, result.view.visible,
                                self.params.fuse_overlap_margin_m)
                    >= self.params.fuse_min_overlap):
                views = (held + [result.view])[-self.params.fuse_max_views:]
            else:
                views = [result.view]
            self.views[object_id] = views
        if len(views) == 1:
            return result
        try:
            fused = fuse(views, self.params)
        except Exception as exc:  # a failed fusion must not cost the new view
            self.rospy.logwarn("mesher_node: %r: fusing %d views failed (%s: %s); the new "
                               "view alone is held", object_id, len(views),
                               type(exc).__name__, exc)
            with self.views_lock:
                self.views[object_id] = [result.view]
            return result
        fused.stats["counts"] = result.stats.get("counts", {})
        return fused

    def _on_look_again(self, request):
        """/safe_teleop/look_again: see the module docstring. One look at a time."""
        from safe_teleop_msgs.srv import LookAgainResponse

        object_id = str(request.id)
        entry = self.registry.get(object_id)
        if entry is None:
            return LookAgainResponse(success=False, message="%r is not held" % object_id)
        if not self.look_lock.acquire(blocking=False):
            return LookAgainResponse(success=False, message="already looking at an object")
        before = entry.mesh.volume_m3
        try:
            pan = float(request.pan_rad) if request.pan_rad > 0 else self.look_pan_rad
            added, message = self._look(object_id, entry, pan)
        except Exception as exc:  # a failed look keeps the obstacle as it was
            self.rospy.logwarn("mesher_node: look_again %r failed: %s", object_id, exc)
            self._status({"event": "look_again_failed", "id": object_id, "reason": str(exc)})
            return LookAgainResponse(success=False, message=str(exc),
                                     volume_before_m3=before, volume_after_m3=before)
        finally:
            self.look_lock.release()
        now = self.registry.get(object_id)
        after = now.mesh.volume_m3 if now is not None else 0.0
        with self.views_lock:
            n_views = len(self.views.get(object_id, []))
        self._status({"event": "looked_again", "id": object_id, "views": n_views,
                      "new_views": added, "volume_before_m3": before,
                      "volume_after_m3": after, "message": message})
        return LookAgainResponse(success=added > 0, message=message, views=n_views,
                                 volume_before_m3=before, volume_after_m3=after)

    def _look(self, object_id: str, entry: Entry, pan_rad: float) -> Tuple[int, str]:
        """Turn the head to each pose of the look, mesh the object in each new cloud, fuse,
        publish; the head goes back to where it was. Returns (views added, message)."""
        from sensor_msgs.msg import JointState, PointCloud2

        from safe_teleop.meshing import look_again
        from safe_teleop.meshing.fusion import ViewHulls, fuse
        from safe_teleop.meshing.fusion import region as fusion_region

        rospy = self.rospy
        state = rospy.wait_for_message("/joint_states", JointState, timeout=self.look_timeout_s)
        names = list(state.name)
        if not all(j in names for j in look_again.HEAD_JOINTS):
            raise BadInput("/joint_states has no head joints")
        home = tuple(float(state.position[names.index(j)]) for j in look_again.HEAD_JOINTS)
        cloud = rospy.wait_for_message(self.camera_topic, PointCloud2, timeout=self.look_timeout_s)
        T_now = self._lookup(cloud.header.frame_id, cloud.header.stamp)
        held_V = entry.mesh.vertices_world
        centre = look_again.centre_head(held_V.mean(axis=0), T_now, home)
        before_entry = entry
        with self.views_lock:
            if not self.views.get(object_id):
                # the held hull is the first view (a fast / paper hull, or restored)
                self.views[object_id] = [ViewHulls(camera_world=T_now[:3, 3].copy(),
                                                   visible=held_V, completed=None)]
        added, notes = 0, []
        for pose in look_again.pan_poses(centre, pan_rad):
            self._move_head(pose)
            try:
                points, T = self._settled_cloud(pose)
            except BadInput as exc:
                notes.append(str(exc))
                continue
            P_world = points @ T[:3, :3].T + T[:3, 3]
            with self.views_lock:
                held_region = fusion_region(self.views[object_id])
            near = look_again.crop(P_world, held_region, self.look_margin_m)
            try:
                res = mesh_object(points[near], T, self.params, pipeline="complete")
            except BadInput as exc:
                notes.append("view at pan %.2f: %s" % (pose[0], exc))
                continue
            if res.view is None:
                notes.append("view at pan %.2f: %s" % (pose[0], res.stats.get(
                    "fallback_reason", "no view")))
                continue
            with self.views_lock:
                views = (self.views[object_id] + [res.view])[-self.params.fuse_max_views:]
                self.views[object_id] = views
            added += 1
        self._move_head(home)
        if added == 0:
            return 0, "no new view: " + "; ".join(notes)
        with self.views_lock:
            views = list(self.views[object_id])
        fused = fuse(views, self.params)
        new_entry = self.registry.put(object_id, fused)
        self._save()
        self._publish_add(new_entry)
        self.pub_markers.publish(self._MarkerArray(markers=before_markers(
            before_entry, self.world_frame, rospy.Time.now())))
        return added, "%d new view(s), %d fused (%s)" % (added, len(views),
                                                         fused.stats.get("fusion"))

    def _move_head(self, pose: Tuple[float, float]) -> None:
        from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

        from safe_teleop.meshing.look_again import HEAD_JOINTS

        traj = JointTrajectory()
        traj.header.stamp = self.rospy.Time.now()
        traj.joint_names = list(HEAD_JOINTS)
        traj.points = [JointTrajectoryPoint(positions=[float(pose[0]), float(pose[1])],
                                            velocities=[0.0, 0.0],
                                            time_from_start=self.rospy.Duration(1.0))]
        self.pub_head.publish(traj)

    def _settled_cloud(self, pose: Tuple[float, float]) -> Tuple[np.ndarray, np.ndarray]:
        """Wait until the head reached ``pose`` (1 deg) and still, then return the next
        camera cloud (camera-frame points, T_world_camera at its stamp)."""
        from sensor_msgs.msg import JointState, PointCloud2

        from safe_teleop.meshing.look_again import HEAD_JOINTS

        rospy = self.rospy
        deadline = time.monotonic() + self.look_timeout_s
        while True:
            if time.monotonic() > deadline:
                raise BadInput("head did not reach pan %.2f tilt %.2f" % pose)
            state = rospy.wait_for_message("/joint_states", JointState,
                                           timeout=self.look_timeout_s)
            names = list(state.name)
            q = [state.position[names.index(j)] for j in HEAD_JOINTS]
            if max(abs(q[0] - pose[0]), abs(q[1] - pose[1])) < 0.0175:
                break
            self._move_head(pose)  # a trajectory may have been dropped
            rospy.sleep(0.1)
        settled = rospy.Time.now()
        while time.monotonic() < deadline:
            cloud = rospy.wait_for_message(self.camera_topic, PointCloud2,
                                           timeout=self.look_timeout_s)
            if cloud.header.stamp > settled:
                T = self._lookup(cloud.header.frame_id, cloud.header.stamp)
                return cloud_to_xyz(cloud), T
        raise BadInput("no camera cloud after the head settled")

    def _publish_add(self, entry: Entry) -> None:
        stamp = self.rospy.Time.now()
        self.pub_objects.publish(mesh_to_collision_object(entry.object_id, entry.mesh,
                                                          self.world_frame, stamp))
        self.pub_markers.publish(self._MarkerArray(
            markers=markers_for(entry, self.world_frame, stamp, self.marker_alpha)))

    def _resend(self, _event=None) -> None:
        for entry in self.registry.snapshot():
            self._publish_add(entry)

    def _on_get(self, _request):
        from safe_teleop_msgs.srv import GetCollisionObjectsResponse

        stamp = self.rospy.Time.now()
        return GetCollisionObjectsResponse(objects=[
            mesh_to_collision_object(e.object_id, e.mesh, self.world_frame, stamp)
            for e in self.registry.snapshot()])


def main(argv: Optional[List[str]] = None) -> None:
    import rospy

    rospy.init_node("mesher_node")
    try:
        MesherNode()
    except BadInput as exc:
        rospy.logfatal("mesher_node: bad parameters: %s", exc)
        raise SystemExit(2) from None
    rospy.spin()
