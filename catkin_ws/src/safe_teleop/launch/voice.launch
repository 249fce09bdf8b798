<!-- Voice commands: speech_node (push-to-talk ASR) + command_node (parser -> ObstacleCommand).
       roslaunch safe_teleop voice.launch source:=microphone
       roslaunch safe_teleop voice.launch asr:=whisper parser:=openai
     Known objects: the global /safe_teleop/objects (list of {name, description}); set
     objects:=false to keep the one already on the parameter server (e.g. from a scene). -->
<launch>
  <arg name="asr" default="pocketsphinx"/>
  <arg name="parser" default="lexicon"/>
  <arg name="source" default="topic"/>
  <arg name="objects" default="true"/>
  <rosparam if="$(arg objects)" ns="safe_teleop">
    objects:
      - {name: ketchup, description: red sauce bottle}
      - {name: mustard, description: yellow sauce bottle}
      - {name: yellow box, description: ""}
      - {name: gray box, description: ""}
  </rosparam>
  <node pkg="safe_teleop" type="speech_node" name="speech_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/speech.yaml"/>
    <param name="backend" value="$(arg asr)"/>
    <param name="source" value="$(arg source)"/>
  </node>
  <node pkg="safe_teleop" type="command_node" name="command_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/command.yaml"/>
    <param name="backend" value="$(arg parser)"/>
  </node>
</launch>
