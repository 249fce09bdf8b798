<!-- safe_teleop_bridge: the whole-body QP controller (C++), with its configuration:
     config/bridge.yaml (controller + node), capsules.yaml, collision_pairs.yaml.
     Needs /robot_description (description:=true loads it with robot_state_publisher). -->
<launch>
  <arg name="description" default="false"/>
  <arg name="use_base" default="false"/>
  <arg name="rate_hz" default="500.0"/>
  <arg name="output" default="screen"/>
  <arg name="realtime_priority" default="0"/>
  <!-- respawn: roslaunch restarts a killed node (it recovers the mesher's obstacles and holds
       until then); launch_prefix: a command put before the node (gdb, nice, another build) -->
  <arg name="respawn" default="false"/>
  <arg name="launch_prefix" default=""/>
  <include if="$(arg description)" file="$(find safe_teleop)/launch/description.launch"/>
  <node pkg="safe_teleop_bridge" type="safe_teleop_bridge_node" name="safe_teleop_bridge"
        output="$(arg output)" required="false" respawn="$(arg respawn)" respawn_delay="0.5"
        launch-prefix="$(arg launch_prefix)">
    <rosparam command="load" file="$(find safe_teleop)/config/bridge.yaml"/>
    <rosparam command="load" file="$(find safe_teleop)/config/capsules.yaml"/>
    <rosparam command="load" ns="collision_pairs" file="$(find safe_teleop)/config/collision_pairs.yaml"/>
    <param name="controller/use_base" value="$(arg use_base)"/>
    <param name="node/rate_hz" value="$(arg rate_hz)"/>
    <param name="node/realtime_priority" value="$(arg realtime_priority)"/>
  </node>
</launch>
