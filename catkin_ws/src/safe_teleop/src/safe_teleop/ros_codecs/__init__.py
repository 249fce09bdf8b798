"""Message <-> numpy codecs shared by several stages (no rospy; message classes imported only
when a message is built). ``pointcloud2``: sensor_msgs/PointCloud2."""
