<!-- The pybullet twin of the TIAGo++ on one scene: sim_node (joint states, world -> base_footprint,
     head camera, segmentation, contacts) + robot_description + robot_state_publisher (robot /tf). -->
<launch>
  <arg name="scene" default="$(find safe_teleop)/scenes/pick_place_000.yaml"/>
  <arg name="config" default="$(find safe_teleop)/config/sim.yaml"/>
  <arg name="camera_rate_hz" default="8.0"/>
  <include file="$(find safe_teleop)/launch/description.launch"/>
  <node pkg="safe_teleop" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="config" value="$(arg config)"/>
    <param name="camera_rate_hz" value="$(arg camera_rate_hz)"/>
  </node>
</launch>
