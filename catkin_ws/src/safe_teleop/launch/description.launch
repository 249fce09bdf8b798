<!-- robot_description (TIAGo++ from the example-robot-data wheel, file:// mesh URIs) and
     robot_state_publisher turning /joint_states into /tf. -->
<launch>
  <arg name="robot" default="tiago_dual"/>
  <arg name="publish_frequency" default="50.0"/>
  <param name="robot_description"
         command="$(find safe_teleop)/scripts/robot_description --robot $(arg robot) --uri-style file"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="$(arg publish_frequency)"/>
  </node>
</launch>
