"""sim_node: the pybullet twin standing in for the TIAGo++ on the ROS graph.

Subscribes (as the real robot's controllers do):
  /arm_left_controller/command, /arm_right_controller/command, /torso_controller/command,
  /head_controller/command   trajectory_msgs/JointTrajectory (the last point's positions;
                             ignored while /safe_teleop/joint_command streams, see below)
  /mobile_base_controller/cmd_vel   geometry_msgs/Twist (base frame; dropped after ~command_timeout)
  /safe_teleop/joint_command   sensor_msgs/JointState (positions by name; the bridge's stream).
      The bridge's trajectory points lie `trajectory_lead_s` ahead (q + q_dot * lead, to be
      reached at time_from_start); applying them at once would put the twin up to
      lead * speed ahead of the controller's own state, so while joint_command arrives (within
      JOINT_COMMAND_FRESH_S) the trajectories are not applied.
  /safe_teleop/{left,right}/gripper   std_msgs/Bool (true = close the hand)
Publishes:
  /joint_states (sensor_msgs/JointState), /tf <world_frame> -> base_footprint (world_frame:
  safe_teleop.frames, default world; the robot's links come
  from robot_state_publisher, started by sim.launch),
  /xtion/rgb/image_raw (rgb8), /xtion/rgb/camera_info, /xtion/depth_registered/points
  (organized XYZRGB PointCloud2 in xtion_rgb_optical_frame, registered to the RGB image),
  /xtion/depth_registered/image_raw (32FC1, m), /sim/segmentation (32SC1 pybullet body ids),
  /sim/objects (std_msgs/String JSON, latched: body id -> name, description, shape, colour),
  /sim/contacts (std_msgs/String JSON: robot-object contacts (count: all, collisions: all but
  with the object the task picks) and the clearance to those obstacles, m).
With ~replay_operator true, sim_node also plays the scene's operator block (a replayed
operator, e.g. for the demo), starting ~replay_delay_s after start-up:
  /safe_teleop/{left,right}/reference (safe_teleop_msgs/CartesianReference, world frame, at
  operator.rate_hz), /safe_teleop/{left,right}/gripper (std_msgs/Bool) and the scene's speech:
  ~speech_mode "transcript" publishes the text on /safe_teleop/transcript (std_msgs/String);
  "audio" speaks it with espeak-ng (or plays the entry's wav) as push-to-talk audio for
  speech_node: /safe_teleop/ptt (std_msgs/Bool) around /safe_teleop/audio
  (std_msgs/Int16MultiArray, 16 kHz mono); "none" stays silent. /sim/operator (std_msgs/String
  JSON) says "started" and "done".
Private parameters: ~scene (scene YAML, required), ~config (sim.yaml; default the package's),
~camera_rate_hz, ~rate_hz, ~camera_width, ~camera_height, ~camera_cull_links (override sim.yaml),
~replay_operator (false), ~replay_delay_s (3.0), ~speech_mode (transcript), ~set_objects_param
(true: /safe_teleop/objects = the scene's objects as {name, description}, for command_node),
~summary_path / ~report_dir (write the replay's summary JSON / a report with the clearance
plot when the operator is done), ~shutdown_when_done (false: then the node exits, and a
roslaunch with required="true" ends), ~settle_s (1.0, measured after the last waypoint).
Bad input (NaN, unknown joints, malformed trajectories) is logged and dropped; the twin keeps
its last valid state.
"""

import json
import queue
import threading
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.frames import world_frame
from safe_teleop.grounding.ros_codec import array_to_image
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop.rotations import from_yaw

CONTROLLERS = ("arm_left_controller", "arm_right_controller", "torso_controller",
               "head_controller")



# s: while /safe_teleop/joint_command arrived this recently, trajectory commands are not applied
JOINT_COMMAND_FRESH_S = 0.2


def trajectory_positions(msg: Any) -> Dict[str, float]:
    """Joint -> position (rad or m) of the last point of a JointTrajectory (BadInput if bad)."""
    if not msg.points:
        raise BadInput("trajectory has no points")
    point = msg.points[-1]
    if len(point.positions) != len(msg.joint_names):
        raise BadInput("trajectory point has %d positions for %d joints"
                       % (len(point.positions), len(msg.joint_names)))
    out = dict(zip(msg.joint_names, (float(v) for v in point.positions)))
    if not all(np.isfinite(v) for v in out.values()):
        raise BadInput("trajectory positions must be finite")
    return out


class SimNode:
    """The ROS shell around Twin + Camera."""

    def __init__(self) -> None:
        import rospy
        import tf2_ros
        from geometry_msgs.msg import Twist
        from sensor_msgs.msg import CameraInfo, Image, JointState, PointCloud2
        from std_msgs.msg import Bool, String
        from trajectory_msgs.msg import JointTrajectory

        from safe_teleop.sim.config import load_sim_config
        from safe_teleop.sim.scenes.scene import load_scene
        from safe_teleop.sim.twin.camera import Camera
        from safe_teleop.sim.twin.robot import Twin

        self.rospy = rospy
        # The world frame the twin's tf and replayed references use (shared by every node).
        self.world_frame = world_frame(rospy.get_param)
        config_path = rospy.get_param("~config", "") or None
        self.config = load_sim_config(config_path)
        node = self.config.node
        node.camera_rate_hz = float(rospy.get_param("~camera_rate_hz", node.camera_rate_hz))
        self.config.twin.rate_hz = float(rospy.get_param("~rate_hz", self.config.twin.rate_hz))
        self.config.camera.width = int(rospy.get_param("~camera_width", self.config.camera.width))
        self.config.camera.height = int(rospy.get_param("~camera_height",
                                                        self.config.camera.height))
        self.config.camera.cull_links = rospy.get_param("~camera_cull_links",
                                                        self.config.camera.cull_links)
        node.validate()
        self.config.twin.validate()
        self.config.camera.validate()
        scene_path = rospy.get_param("~scene", "")
        if not scene_path:
            raise BadInput("~scene (a scene YAML file) is required")
        self.scene = load_scene(scene_path)
        if rospy.get_param("~set_objects_param", True):
            # first thing: speech_node reads its vocabulary from here once, at its start-up
            rospy.set_param("/safe_teleop/objects", [
                {"name": o.name, "description": o.description} for o in self.scene.objects])
        self.lock = threading.Lock()
        self.twin = Twin(self.scene, self.config.twin)
        self.camera = Camera(self.twin, self.config.camera)
        self.last_twist_time = None
        self.last_joint_command_time = None
        self.rejected = 0

        self.pub_joints = rospy.Publisher("/joint_states", JointState, queue_size=5)
        self.pub_rgb = rospy.Publisher("/xtion/rgb/image_raw", Image, queue_size=2)
        self.pub_info = rospy.Publisher("/xtion/rgb/camera_info", CameraInfo, queue_size=2)
        self.pub_points = rospy.Publisher("/xtion/depth_registered/points", PointCloud2,
                                          queue_size=2)
        self.pub_depth = rospy.Publisher("/xtion/depth_registered/image_raw", Image, queue_size=2)
        self.pub_seg = rospy.Publisher("/sim/segmentation", Image, queue_size=2)
        self.pub_contacts = rospy.Publisher("/sim/contacts", String, queue_size=5)
        self.pub_objects = rospy.Publisher("/sim/objects", String, queue_size=1, latch=True)
        self.tf = tf2_ros.TransformBroadcaster()
        self.pub_objects.publish(String(data=json.dumps(self.objects_table())))

        for name in CONTROLLERS:
            rospy.Subscriber("/%s/command" % name, JointTrajectory, self._on_trajectory,
                             callback_args=name, queue_size=5)
        rospy.Subscriber("/mobile_base_controller/cmd_vel", Twist, self._on_twist, queue_size=5)
        rospy.Subscriber("/safe_teleop/joint_command", JointState, self._on_joint_command,
                         queue_size=5)
        for side in ("left", "right"):
            rospy.Subscriber("/safe_teleop/%s/gripper" % side, Bool, self._on_gripper,
                             callback_args=side, queue_size=5)
        self.Bool, self.String = Bool, String
        self.JointState, self.CameraInfo = JointState, CameraInfo
        self.replay_operator = bool(rospy.get_param("~replay_operator", False))
        self.replay_delay_s = float(rospy.get_param("~replay_delay_s", 3.0))
        self.speech_mode = str(rospy.get_param("~speech_mode", "transcript"))
        self.summary_path = str(rospy.get_param("~summary_path", ""))
        self.report_dir = str(rospy.get_param("~report_dir", ""))
        self.shutdown_when_done = bool(rospy.get_param("~shutdown_when_done", False))
        self.settle_s = float(rospy.get_param("~settle_s", 1.0))
        if self.speech_mode not in ("transcript", "audio", "none"):
            raise BadInput("~speech_mode must be transcript, audio or none, got %r"
                           % self.speech_mode)

    # ---------------------------------------------------------------------------- inputs
    def _reject(self, what: str, exc: Exception) -> None:
        self.rejected += 1
        self.rospy.logwarn_throttle(2.0, "sim_node: dropped %s: %s" % (what, exc))

    def _on_trajectory(self, msg: Any, controller: str) -> None:
        last = self.last_joint_command_time
        if last is not None and self.rospy.get_time() - last < JOINT_COMMAND_FRESH_S:
            return  # the bridge's exact state stream wins (see the module docstring)
        try:
            positions = trajectory_positions(msg)
            with self.lock:
                ignored = self.twin.command_joints(positions)
            if ignored:
                self.rospy.logwarn_throttle(5.0, "sim_node: %s: unknown joints %s ignored"
                                            % (controller, ignored))
        except (BadInput, ValueError, TypeError) as exc:
            self._reject("/%s/command" % controller, exc)

    def _on_joint_command(self, msg: Any) -> None:
        try:
            if len(msg.position) != len(msg.name):
                raise BadInput("%d positions for %d names" % (len(msg.position), len(msg.name)))
            with self.lock:
                self.twin.command_joints(dict(zip(msg.name, (float(v) for v in msg.position))))
            self.last_joint_command_time = self.rospy.get_time()
        except (BadInput, ValueError, TypeError) as exc:
            self._reject("/safe_teleop/joint_command", exc)

    def _on_twist(self, msg: Any) -> None:
        try:
            with self.lock:
                self.twin.command_base_twist(msg.linear.x, msg.linear.y, msg.angular.z)
            self.last_twist_time = self.rospy.get_time()
        except BadInput as exc:
            self._reject("/mobile_base_controller/cmd_vel", exc)

    def _on_gripper(self, msg: Any, side: str) -> None:
        with self.lock:
            self.twin.set_gripper(side, 1.0 if msg.data else 0.0)

    # --------------------------------------------------------------------------- outputs
    def objects_table(self) -> List[Dict[str, Any]]:
        """The id -> object mapping of the segmentation image."""
        table = [{"id": int(self.twin.robot), "name": "robot", "description": "the robot",
                  "shape": "robot"}]
        for body, obj in sorted(self.twin.objects.items()):
            table.append({"id": int(body), "name": obj.name, "description": obj.description,
                          "shape": obj.shape, "color": list(obj.color)})
        return table

    def publish_state(self, stamp: Any) -> None:
        from geometry_msgs.msg import TransformStamped

        with self.lock:
            names, positions = self.twin.joint_state()
            x, y, yaw = (float(v) for v in self.twin.base)
        msg = self.JointState(name=names, position=positions)
        msg.header.stamp = stamp
        self.pub_joints.publish(msg)
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = self.world_frame
        t.child_frame_id = "base_footprint"
        t.transform.translation.x, t.transform.translation.y = x, y
        (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
         t.transform.rotation.w) = (float(v) for v in from_yaw(yaw))
        self.tf.sendTransform(t)

    def publish_camera(self, stamp: Any) -> None:
        from std_msgs.msg import Header

        with self.lock:
            frame = self.camera.render()
        header = Header(stamp=stamp, frame_id=self.camera.params.frame)
        self.pub_rgb.publish(array_to_image(frame.rgb, header, "rgb8"))
        info = self.CameraInfo()
        info.header = header
        info.height, info.width = frame.rgb.shape[:2]
        info.distortion_model = "plumb_bob"
        info.D = [0.0] * 5
        info.K = [float(v) for v in frame.K.flatten()]
        info.R = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
        info.P = [frame.K[0, 0], 0.0, frame.K[0, 2], 0.0, 0.0, frame.K[1, 1], frame.K[1, 2], 0.0,
                  0.0, 0.0, 1.0, 0.0]
        self.pub_info.publish(info)
        self.pub_points.publish(xyz_to_cloud(frame.cloud, header, rgb=frame.rgb))
        self.pub_depth.publish(array_to_image(frame.depth_m.astype(np.float32), header, "32FC1"))
        self.pub_seg.publish(array_to_image(frame.segmentation.astype(np.int32), header,
                                          "32SC1"))

    def publish_contacts(self, stamp: Any) -> None:
        with self.lock:
            contacts = self.twin.contacts()
            closest = self.twin.closest()
        pick = self.scene.task.pick
        obstacles = {n: d for n, (d, _) in closest.items() if n != pick}
        clearance = min(list(obstacles.values()) or [self.twin.params.clearance_query_m])
        self.pub_contacts.publish(self.String(data=json.dumps({
            "stamp": stamp.to_sec(), "count": len(contacts),
            "collisions": sum(1 for c in contacts if c.object != pick),
            "min_clearance_m": round(clearance, 4),
            "contacts": [{"object": c.object, "link": c.link, "distance_m": round(c.distance_m, 4)}
                         for c in contacts[:20]]})))

    def spin(self) -> None:
        rospy = self.rospy
        rate_hz = self.config.twin.rate_hz
        rate = rospy.Rate(rate_hz)
        camera = threading.Thread(target=self._camera_loop, name="sim_camera", daemon=True)
        camera.start()
        if self.replay_operator:
            threading.Thread(target=self._operator_loop, name="sim_operator", daemon=True).start()
        contacts_every = max(1, int(round(rate_hz / self.config.node.contacts_rate_hz)))
        k = 0
        rospy.loginfo("sim_node: scene %s, %d objects, %.0f Hz, camera %.1f Hz"
                      % (self.scene.name, len(self.scene.objects), rate_hz,
                         self.config.node.camera_rate_hz))
        while not rospy.is_shutdown():
            now = rospy.get_time()
            with self.lock:
                if (self.last_twist_time is not None
                        and now - self.last_twist_time > self.config.node.command_timeout_s):
                    self.twin.command_base_twist(0.0, 0.0, 0.0)
                    self.last_twist_time = None
                self.twin.step(1.0 / rate_hz)
            stamp = rospy.Time.now()
            self.publish_state(stamp)
            if k % contacts_every == 0:
                self.publish_contacts(stamp)
            k += 1
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break
        camera.join(timeout=2.0)
        with self.lock:
            self.twin.close()

    def _camera_loop(self) -> None:
        """Render and publish the head camera at ~camera_rate_hz (its own thread)."""
        rospy = self.rospy
        rate = rospy.Rate(self.config.node.camera_rate_hz)
        while not rospy.is_shutdown():
            try:
                self.publish_camera(rospy.Time.now())
            except Exception as exc:  # a failed frame is logged, the next one is tried
                rospy.logerr_throttle(5.0, "sim_node: camera frame failed: %s" % exc)
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break


    # ------------------------------------------------------------------- replayed operator
    def _speak(self, entry: Any, publishers: Dict[str, Any]) -> None:
        """Say one speech entry the configured way (errors are logged, never raised)."""
        rospy = self.rospy
        try:
            if self.speech_mode == "transcript":
                if entry.text is None:
                    raise BadInput("speech entry at t=%.2f is a wav: use ~speech_mode audio"
                                   % entry.t)
                publishers["transcript"].publish(self.String(data=entry.text))
            elif self.speech_mode == "audio":
                from std_msgs.msg import Int16MultiArray

                from safe_teleop.speech import audio as audio_utils
                from safe_teleop.speech import espeak

                sound = (espeak.synthesize(entry.text) if entry.text is not None
                         else audio_utils.load_wav(entry.wav))
                pcm = audio_utils.to_pcm16(audio_utils.resample(sound.samples, sound.rate_hz))
                publishers["ptt"].publish(self.Bool(data=True))
                rospy.sleep(0.1)
                chunk = 1600  # 0.1 s at 16 kHz
                for k in range(0, pcm.size, chunk):
                    publishers["audio"].publish(Int16MultiArray(
                        data=[int(v) for v in pcm[k:k + chunk]]))
                    rospy.sleep(0.02)
                rospy.sleep(0.1)
                publishers["ptt"].publish(self.Bool(data=False))
            rospy.loginfo("sim_node: operator says %r" % (entry.text or entry.wav))
        except (BadInput, OSError) as exc:
            rospy.logerr("sim_node: could not say speech entry: %s" % exc)

    def _operator_loop(self) -> None:
        """Publish the scene's operator references, grippers and speech in (ROS) time."""
        from std_msgs.msg import Int16MultiArray

        from safe_teleop.sim.scenes.scene import reference_at
        from safe_teleop.vr.ros_codec import cartesian_reference
        from safe_teleop_msgs.msg import CartesianReference

        rospy = self.rospy
        pubs = {side: rospy.Publisher("/safe_teleop/%s/reference" % side, CartesianReference,
                                      queue_size=10) for side in ("left", "right")}
        grippers = {side: rospy.Publisher("/safe_teleop/%s/gripper" % side, self.Bool,
                                          queue_size=2, latch=True) for side in ("left", "right")}
        speech_pubs = {"transcript": rospy.Publisher("/safe_teleop/transcript", self.String,
                                                     queue_size=5),
                       "ptt": rospy.Publisher("/safe_teleop/ptt", self.Bool, queue_size=5),
                       "audio": rospy.Publisher("/safe_teleop/audio", Int16MultiArray,
                                                queue_size=50)}
        status = rospy.Publisher("/sim/operator", self.String, queue_size=2, latch=True)
        # one speaker: utterances are said one after the other, never overlapping
        said: "queue.Queue[Any]" = queue.Queue()

        def speaker() -> None:
            while not rospy.is_shutdown():
                try:
                    entry = said.get(timeout=0.2)
                except queue.Empty:
                    continue
                self._speak(entry, speech_pubs)
                rospy.sleep(0.3)

        threading.Thread(target=speaker, name="sim_speaker", daemon=True).start()
        rospy.sleep(self.replay_delay_s)
        op = self.scene.operator
        speech = list(self.scene.speech)
        from safe_teleop.sim.evaluation.metrics import RunMetrics
        from safe_teleop.sim.evaluation.replay import obstacle_names
        from safe_teleop.sim.scenes.generator import blockers

        metrics = RunMetrics(obstacles=obstacle_names(self.scene), named=blockers(self.scene))
        images: Dict[str, Any] = {}
        if self.report_dir:
            from safe_teleop.sim.evaluation.report import overview_image

            with self.lock:
                images["scene"] = overview_image(self.twin)
                images["head_camera"] = self.camera.render().rgb
        record_every = max(1, int(round(op.rate_hz / 10.0)))
        k = 0
        start = rospy.get_time()
        end = op.duration()
        status.publish(self.String(data=json.dumps({"state": "started", "scene": self.scene.name,
                                                    "duration_s": end})))
        last_gripper: Dict[str, Any] = {"left": None, "right": None}
        rate = rospy.Rate(op.rate_hz)
        while not rospy.is_shutdown():
            t = rospy.get_time() - start
            while speech and speech[0].t <= t:
                said.put(speech.pop(0))
            for side in ("left", "right"):
                ref = reference_at(op.track(side), t)
                if ref is None:
                    continue
                pubs[side].publish(cartesian_reference(
                    side, ref.position, ref.quaternion, ref.engaged, self.world_frame,
                    rospy.Time.now(), linear=ref.linear_velocity))
                if ref.gripper != last_gripper[side]:
                    grippers[side].publish(self.Bool(data=ref.gripper == "closed"))
                    last_gripper[side] = ref.gripper
            if k % record_every == 0:
                refs = {side: reference_at(op.track(side), t) for side in ("left", "right")}
                with self.lock:
                    metrics.record(self.twin, t, op.frames,
                                   {s: (r.position if r is not None and r.engaged else None)
                                    for s, r in refs.items()})
            k += 1
            if t > end + self.settle_s:
                break
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                return
        summary: Dict[str, Any] = {"scene": self.scene.name, "mode": "live ROS graph"}
        summary.update(metrics.summary())
        summary["speech"] = [s.text or s.wav for s in self.scene.speech]
        if self.report_dir:
            from safe_teleop.sim.evaluation.report import write_report

            summary["report"] = str(write_report(Path(self.report_dir), self.scene,
                                                 {"with avoidance": metrics},
                                                 {"live": summary}, images))
        if self.summary_path:
            Path(self.summary_path).parent.mkdir(parents=True, exist_ok=True)
            Path(self.summary_path).write_text(json.dumps(summary, indent=2))
        rospy.loginfo("sim_node: operator done on %s: collided %s, %d contacts, min clearance "
                      "%s m (%s), tracking RMSE %s m; summary %s, report %s"
                      % (self.scene.name, summary["collided"], summary["contacts"],
                         summary["min_clearance_m"], summary["min_clearance_object"],
                         summary["tracking_rmse_m"], self.summary_path or "-",
                         summary.get("report", "-")))
        status.publish(self.String(data=json.dumps({"state": "done", "scene": self.scene.name,
                                                    "duration_s": end,
                                                    "collided": summary["collided"],
                                                    "min_clearance_m":
                                                        summary["min_clearance_m"]})))
        if self.shutdown_when_done:
            rospy.sleep(0.5)
            rospy.signal_shutdown("operator replay done")


def main() -> None:
    import rospy

    rospy.init_node("sim_node")
    try:
        node = SimNode()
    except BadInput as exc:
        rospy.logfatal("sim_node: %s" % exc)
        raise SystemExit(2) from None
    node.spin()
