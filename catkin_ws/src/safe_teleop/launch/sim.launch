<!-- The pybullet twin of the TIAGo++ on one scene: sim_node (joint states, world -> base_footprint,
     head camera, segmentation, contacts) + robot_description + robot_state_publisher (robot /tf).
     replay_operator:=true also plays the scene's operator (references, grippers, speech);
     summary_path:=X.json report_dir:=DIR write what happened, shutdown_when_done:=true ends it.
       roslaunch safe_teleop sim.launch scene:=/path/to/scene.yaml replay_operator:=true -->
<launch>
  <arg name="scene" default="$(find safe_teleop)/scenes/pick_place_000.yaml"/>
  <arg name="config" default="$(find safe_teleop)/config/sim.yaml"/>
  <arg name="camera_rate_hz" default="8.0"/>
  <arg name="replay_operator" default="false"/>
  <arg name="replay_delay_s" default="3.0"/>
  <arg name="speech_mode" default="transcript"/>
  <arg name="summary_path" default=""/>
  <arg name="report_dir" default=""/>
  <arg name="shutdown_when_done" default="false"/>
  <!-- graph:=true also starts the rest of the stack on the twin: voice (speech_node +
       command_node, known objects from the scene), segmentation (grounding:=pixels, no
       weights; grounding:=oracle for diagnosis only), mesher, bridge -->
  <arg name="graph" default="false"/>
  <arg name="asr" default="pocketsphinx"/>
  <arg name="grounding" default="pixels"/>
  <include file="$(find safe_teleop)/launch/description.launch"/>
  <node pkg="safe_teleop" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="config" value="$(arg config)"/>
    <param name="camera_rate_hz" value="$(arg camera_rate_hz)"/>
    <param name="replay_operator" value="$(arg replay_operator)"/>
    <param name="replay_delay_s" value="$(arg replay_delay_s)"/>
    <param name="speech_mode" value="$(arg speech_mode)"/>
    <param name="summary_path" value="$(arg summary_path)"/>
    <param name="report_dir" value="$(arg report_dir)"/>
    <param name="shutdown_when_done" value="$(arg shutdown_when_done)"/>
  </node>
  <group if="$(arg graph)">
    <include file="$(find safe_teleop)/launch/voice.launch">
      <arg name="objects" value="false"/>
      <arg name="asr" value="$(arg asr)"/>
    </include>
    <include file="$(find safe_teleop)/launch/segmentation.launch">
      <arg name="backend" value="$(arg grounding)"/>
    </include>
    <include file="$(find safe_teleop)/launch/mesher.launch"/>
    <include file="$(find safe_teleop)/launch/bridge.launch"/>
  </group>
</launch>
