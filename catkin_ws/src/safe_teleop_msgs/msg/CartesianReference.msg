# Operator reference for one end effector, published by vr_node at the controller rate.
# header.frame_id: the robot's world frame (pose and twist are expressed in it).
Header header

# Which arm this reference drives: "left" or "right".
string arm

# Desired end-effector pose T_r (metres, unit quaternion x y z w).
geometry_msgs/Pose pose

# Feedforward velocity [v_r; w_r] of the reference (m/s, rad/s), world frame.
geometry_msgs/Twist feedforward

# Clutch: true while the operator drives this arm; false holds the arm where it is.
bool engaged
