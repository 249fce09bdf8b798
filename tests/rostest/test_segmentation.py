#!/usr/bin/env python3
"""rostest: segmentation_node (oracle backend) grounds phrases in a rendered pybullet frame.

The test renders the grounding test scene (table, yellow box, ketchup, blue ball), publishes it
as the twin would (RGB, organized cloud or depth + CameraInfo, 32SC1 segmentation, the object
table on /sim/objects) at 5 Hz, sends ObstacleCommands and checks the SegmentedObjectArray.
~input (cloud | depth) says which camera topics to publish.
"""

import json
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from std_msgs.msg import Header, String

from safe_teleop.grounding import ros_codec
from safe_teleop.ros_codecs.pointcloud2 import xyz_to_cloud
from safe_teleop_eval.grounding.synthetic_scene import render_scene
from safe_teleop_msgs.msg import ObstacleCommand, SegmentedObjectArray

FRAME = "xtion_rgb_optical_frame"


def cloud_points(msg):
    return np.frombuffer(bytes(msg.data), dtype="<f4").reshape(-1, 3)


class CameraHarness(unittest.TestCase):
    """Publishes the rendered frame as the twin would and sends commands (no tests itself)."""

    @classmethod
    def setUpClass(cls):
        cls.mode = rospy.get_param("~input", "cloud")
        cls.frame = render_scene()
        cls.results = []
        cls.status = []
        cls.cond = threading.Condition()
        cls.result_sub = rospy.Subscriber("/safe_teleop/segmented_objects",
                                          SegmentedObjectArray, cls._on_result)
        rospy.Subscriber("/segmentation_node/status", String, cls._on_status)
        cls.cmd_pub = rospy.Publisher("/safe_teleop/obstacle_command", ObstacleCommand,
                                      queue_size=5)
        cls.pubs = {"rgb": rospy.Publisher("/xtion/rgb/image_raw", Image, queue_size=2),
                    "seg": rospy.Publisher("/sim/segmentation", Image, queue_size=2),
                    "cloud": rospy.Publisher("/xtion/depth_registered/points", PointCloud2,
                                             queue_size=2),
                    "depth": rospy.Publisher("/xtion/depth_registered/image_raw", Image,
                                             queue_size=2),
                    "info": rospy.Publisher("/xtion/depth_registered/camera_info", CameraInfo,
                                            queue_size=2)}
        cls.objects_pub = rospy.Publisher("/sim/objects", String, queue_size=1, latch=True)
        cls.objects_pub.publish(String(data=json.dumps(cls.frame.object_table())))
        cls.stop = False
        cls.garbage = False
        cls.camera = threading.Thread(target=cls._publish_camera, daemon=True)
        cls.camera.start()

    @classmethod
    def tearDownClass(cls):
        cls.stop = True

    @classmethod
    def _on_result(cls, msg):
        with cls.cond:
            cls.results.append(msg)
            cls.cond.notify_all()

    @classmethod
    def _on_status(cls, msg):
        with cls.cond:
            cls.status.append(json.loads(msg.data))
            cls.cond.notify_all()

    @classmethod
    def _publish_camera(cls):
        f = cls.frame
        K = f.intrinsics
        rate = rospy.Rate(5.0)
        while not rospy.is_shutdown() and not cls.stop:
            header = Header(stamp=rospy.Time.now(), frame_id=FRAME)
            cls.pubs["rgb"].publish(ros_codec.array_to_image(f.rgb, header, "rgb8"))
            cls.pubs["seg"].publish(ros_codec.array_to_image(f.segmentation, header, "32SC1"))
            garbage = cls.garbage
            if cls.mode == "cloud":
                cloud = xyz_to_cloud(f.cloud, header)
                if garbage:     # an unorganized cloud: cannot be registered to the image
                    cloud.height, cloud.width = 1, cloud.height * cloud.width
                    cloud.row_step = cloud.width * cloud.point_step
                cls.pubs["cloud"].publish(cloud)
            else:
                depth = f.depth_m[:-8] if garbage else f.depth_m   # disagrees with the info
                cls.pubs["depth"].publish(ros_codec.array_to_image(depth, header, "32FC1"))
                info = CameraInfo(header=header, width=K.width, height=K.height,
                                  K=[K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1])
                cls.pubs["info"].publish(info)
            rate.sleep()

    def command(self, enable, timeout_s=30.0):
        """Send one ObstacleCommand and return the SegmentedObjectArray that answers it."""
        with self.cond:
            start = len(self.results)
            self.status_start = len(self.status)
        cmd = ObstacleCommand(transcript="avoid " + " and ".join(enable), enable=list(enable),
                              backend="test")
        deadline = rospy.get_time() + timeout_s
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            # both directions connected, else the command or its answer is lost in the handshake
            if self.cmd_pub.get_num_connections() > 0 \
                    and self.result_sub.get_num_connections() > 0:
                break
            rospy.sleep(0.1)
        self.cmd_pub.publish(cmd)
        with self.cond:
            while len(self.results) == start and rospy.get_time() < deadline:
                self.cond.wait(0.2)
            self.assertGreater(len(self.results), start, "no SegmentedObjectArray for %s"
                               % enable)
            return self.results[start]

    def status_for(self, phrases, timeout_s=10.0):
        """The ~status report about ``phrases`` of the last command (it may trail the result)."""
        deadline = rospy.get_time() + timeout_s
        with self.cond:
            while rospy.get_time() < deadline:
                for st in reversed(self.status[getattr(self, "status_start", 0):]):
                    if st.get("phrases") == list(phrases):
                        return st
                self.cond.wait(0.1)
        self.fail("no status for %s" % (phrases,))

    def wait_for_frames(self):
        """Until the node has a frame: commands before that come back all not_found."""
        deadline = rospy.get_time() + 30.0
        while rospy.get_time() < deadline:
            res = self.command(["ketchup"])
            if res.objects:
                return res
            rospy.sleep(0.5)
        self.fail("segmentation_node never grounded 'ketchup': status %s" % self.status[-1:])



class SegmentationTest(CameraHarness):
    def test_1_grounds_known_objects_and_reports_not_found(self):
        self.wait_for_frames()
        res = self.command(["ketchup", "green mug", "the blue ball"])
        self.assertEqual(res.header.frame_id, FRAME)
        self.assertEqual(list(res.not_found), ["green mug"])
        by_phrase = {o.phrase: o for o in res.objects}
        self.assertEqual(sorted(by_phrase), ["ketchup", "the blue ball"])
        ketchup = by_phrase["ketchup"]
        self.assertEqual(ketchup.id, "ketchup")
        self.assertEqual(ketchup.score, 1.0)
        self.assertEqual(ketchup.cloud.header.frame_id, FRAME)
        pts = cloud_points(ketchup.cloud)
        expected = self.frame.cloud[self.frame.segmentation == 2]
        self.assertEqual(pts.shape, expected.shape)
        np.testing.assert_allclose(pts, expected, atol=1e-4)
        ball = cloud_points(by_phrase["the blue ball"].cloud)
        self.assertEqual(ball.shape[0], int((self.frame.segmentation == 3).sum()))
        status = self.status_for(["ketchup", "green mug", "the blue ball"])
        self.assertEqual(status["backend"], "oracle")
        self.assertEqual(status["not_found"], ["green mug"])

    def test_2_bad_input_is_reported_and_the_node_keeps_working(self):
        self.wait_for_frames()
        res = self.command(["   "])
        self.assertEqual(list(res.not_found), ["   "])
        self.assertEqual(len(res.objects), 0)
        self.assertIn("no words", self.status_for(["   "])["error"])
        res = self.command(["ball"])
        self.assertEqual([o.phrase for o in res.objects], ["ball"])


    def test_3_malformed_camera_data_is_reported_and_the_node_recovers(self):
        self.wait_for_frames()
        type(self).garbage = True
        try:
            deadline = rospy.get_time() + 20.0
            status = {}
            while rospy.get_time() < deadline:
                res = self.command(["ketchup"])
                status = self.status_for(["ketchup"])
                if "error" in status:
                    break
                rospy.sleep(0.3)    # a good frame may still be the newest
            self.assertEqual(list(res.not_found), ["ketchup"])
            self.assertEqual(len(res.objects), 0)
            self.assertIn("not organized" if self.mode == "cloud" else "camera info says",
                          status.get("error", ""))
        finally:
            type(self).garbage = False
        res = self.wait_for_frames()
        self.assertEqual([o.phrase for o in res.objects], ["ketchup"])


if __name__ == "__main__":
    rospy.init_node("test_segmentation")
    rostest.rosrun("safe_teleop", "segmentation", SegmentationTest, sys.argv)
