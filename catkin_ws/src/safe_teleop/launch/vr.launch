<!-- vr_node: the operator's controllers -> /safe_teleop/{left,right}/reference, gripper, ptt.
     roslaunch safe_teleop vr.launch                                  (Vive controllers, SteamVR)
     roslaunch safe_teleop vr.launch backend:=scripted                (the twin's synthetic operator)
     roslaunch safe_teleop vr.launch backend:=replay file:=STREAM.csv (a recorded stream)
     roslaunch safe_teleop vr.launch calibrate:=true out:=BOX.yaml    (vr_calibrate instead) -->
<launch>
  <arg name="backend" default="openvr"/>
  <arg name="file" default=""/>
  <arg name="loop" default="false"/>
  <arg name="scenario" default="sweep"/>
  <arg name="workspace" default="$(find safe_teleop)/config/workspace_default.yaml"/>
  <arg name="mapping" default="$(find safe_teleop)/config/vr_buttons.yaml"/>
  <arg name="position_scale" default="0.7"/>
  <!-- world_frame: empty = /safe_teleop/world_frame, else world (safe_teleop.frames) -->
  <arg name="world_frame" default=""/>
  <arg name="calibrate" default="false"/>
  <arg name="duration_s" default="30.0"/>
  <arg name="out" default="$(env HOME)/.ros/safe_teleop_workspace.yaml"/>

  <node unless="$(arg calibrate)" pkg="safe_teleop" type="vr_node" name="vr_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/vr.yaml"/>
    <param name="backend" value="$(arg backend)"/>
    <param name="replay/file" value="$(arg file)"/>
    <param name="replay/loop" value="$(arg loop)"/>
    <param name="scripted/scenario" value="$(arg scenario)"/>
    <param name="workspace" value="$(arg workspace)"/>
    <param name="mapping" value="$(arg mapping)"/>
    <param name="position_scale" value="$(arg position_scale)"/>
    <param if="$(eval arg('world_frame') != '')" name="world_frame" value="$(arg world_frame)"/>
  </node>

  <node if="$(arg calibrate)" pkg="safe_teleop" type="vr_calibrate" name="vr_calibrate"
        output="screen" required="true">
    <rosparam command="load" file="$(find safe_teleop)/config/vr.yaml"/>
    <param name="backend" value="$(arg backend)"/>
    <param name="replay/file" value="$(arg file)"/>
    <param name="scripted/scenario" value="$(arg scenario)"/>
    <param name="mapping" value="$(arg mapping)"/>
    <param name="position_scale" value="$(arg position_scale)"/>
    <param if="$(eval arg('world_frame') != '')" name="world_frame" value="$(arg world_frame)"/>
    <param name="duration_s" value="$(arg duration_s)"/>
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
