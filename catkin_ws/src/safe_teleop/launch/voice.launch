<!-- Voice commands: speech_node (push-to-talk ASR) + command_node (parser -> ObstacleCommand).
       roslaunch safe_teleop voice.launch source:=microphone
       roslaunch safe_teleop voice.launch asr:=whisper parser:=openai
       roslaunch safe_teleop voice.launch objects_file:=/path/to/lab_objects.yaml
     Known objects: ~objects, else the global /safe_teleop/objects (a scene's, set by sim_node),
     else the objects file (default config/objects.yaml, the lab's; format there; the demo's are
     config/demo_objects.yaml). objects:=false passes no file: only /safe_teleop/objects. -->
<launch>
  <arg name="asr" default="pocketsphinx"/>
  <arg name="parser" default="lexicon"/>
  <arg name="source" default="topic"/>
  <arg name="objects" default="true"/>
  <arg name="objects_file" default="$(find safe_teleop)/config/objects.yaml"/>
  <arg if="$(arg objects)" name="_objects_file" value="$(arg objects_file)"/>
  <arg unless="$(arg objects)" name="_objects_file" value=""/>
  <node pkg="safe_teleop" type="speech_node" name="speech_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/speech.yaml"/>
    <param name="backend" value="$(arg asr)"/>
    <param name="source" value="$(arg source)"/>
    <param name="objects_file" value="$(arg _objects_file)"/>
  </node>
  <node pkg="safe_teleop" type="command_node" name="command_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/command.yaml"/>
    <param name="backend" value="$(arg parser)"/>
    <param name="objects_file" value="$(arg _objects_file)"/>
  </node>
</launch>
