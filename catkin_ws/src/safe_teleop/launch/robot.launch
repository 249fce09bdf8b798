<!-- The bridge on the robot, on the robot's own URDF (README "On the robot with rosrun", steps
     1-3 and 5, in one file; docs/robot.md). On the robot PC, with PAL's bringup running:
       roslaunch safe_teleop robot.launch                         # Hey5 hands
       roslaunch safe_teleop robot.launch profile:=$(rospack find safe_teleop)/config/robot_pal_gripper.yaml
     robot_bridge checks the profile against /robot_description (every missing link and joint
     named, the launch stops), sets the bridge's end-effector links from the profile, fits the
     capsules and generates the self-collision pairs of that URDF (cached by its hash in
     ~/.ros/safe_teleop; pairs:=FILE uses a list of your own, checked against the capsules),
     then becomes the bridge node. -->
<launch>
  <arg name="profile" default="$(find safe_teleop)/config/robot.yaml"/>
  <arg name="pairs" default=""/>
  <!-- generate_args: more generate-pairs options in one string when pairs is empty (the
       sample count, the seed, the clearance geometry: safe-teleop generate-pairs -h) -->
  <arg name="generate_args" default=""/>
  <arg name="bridge_config" default="$(find safe_teleop)/config/bridge.yaml"/>
  <rosparam command="load" file="$(arg profile)" ns="/safe_teleop"/>
  <node pkg="safe_teleop" type="robot_bridge" name="safe_teleop_bridge" output="screen"
        required="true" args="--pairs '$(arg pairs)' --generate-args='$(arg generate_args)'">
    <rosparam command="load" file="$(arg bridge_config)"/>
  </node>
</launch>
