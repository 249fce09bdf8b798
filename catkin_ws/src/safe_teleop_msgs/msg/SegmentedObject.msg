# The 3-D points of one grounded object.
Header header

# Object id used downstream (the CollisionObject id).
string id

# The phrase that was grounded (what the detector was asked for).
string phrase

# Detection confidence in [0, 1].
float32 score

# The object's points, in the camera frame (cloud.header.frame_id).
sensor_msgs/PointCloud2 cloud
