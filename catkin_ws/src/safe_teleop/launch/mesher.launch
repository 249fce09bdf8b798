<!-- mesher_node: /safe_teleop/segmented_objects -> /collision_object (+ rviz markers),
     parameters from config/mesher.yaml. See docs/meshing.md. -->
<launch>
  <!-- complete (default): the whole object from one view, always containing the fast hull;
       fast: the visible surface only; paper: the paper's pipeline (docs/meshing.md) -->
  <arg name="pipeline" default="complete"/>
  <!-- world_frame: empty = /safe_teleop/world_frame, else world (safe_teleop.frames) -->
  <arg name="world_frame" default=""/>
  <node pkg="safe_teleop" type="mesher_node" name="mesher_node" output="screen">
    <rosparam command="load" file="$(find safe_teleop)/config/mesher.yaml"/>
    <param name="pipeline" value="$(arg pipeline)"/>
    <param if="$(eval arg('world_frame') != '')" name="world_frame"
           value="$(arg world_frame)"/>
  </node>
  <!-- the table plane from the head cloud as the obstacle support_surface (its own, smaller
       safety distance in the bridge); support_surface:=false leaves it out -->
  <arg name="support_surface" default="true"/>
  <!-- ... and a shelf's board / back panel over and behind it (support_board, support_back) -->
  <arg name="furniture" default="true"/>
  <node if="$(arg support_surface)" pkg="safe_teleop" type="support_surface_node"
        name="support_surface_node" output="screen">
    <param if="$(eval arg('world_frame') != '')" name="world_frame" value="$(arg world_frame)"/>
    <param name="furniture" value="$(arg furniture)"/>
  </node>
</launch>
