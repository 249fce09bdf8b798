<!-- segmentation_node: ObstacleCommand phrases -> SegmentedObjectArray (config/segmentation.yaml).
     backend: pixels (default: no weights, support plane + segments + colour/shape/place
     descriptions, any registered RGB-D frame), oracle (the pybullet twin's segmentation, for
     diagnosis only) or transformers (Grounding DINO + SAM; weights from a local directory or
     the Hugging Face cache, see docs/grounding.md). -->
<launch>
  <arg name="backend" default="pixels"/>
  <arg name="detector_model" default="IDEA-Research/grounding-dino-tiny"/>
  <arg name="mask_model" default="facebook/sam-vit-base"/>
  <arg name="device" default="auto"/>
  <arg name="input" default="auto"/>
  <node pkg="safe_teleop" type="segmentation_node" name="segmentation_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/segmentation.yaml"/>
    <param name="input" value="$(arg input)"/>
    <param name="grounding/backend" value="$(arg backend)"/>
    <param name="grounding/detector_model" value="$(arg detector_model)"/>
    <param name="grounding/mask_model" value="$(arg mask_model)"/>
    <param name="grounding/device" value="$(arg device)"/>
  </node>
</launch>
