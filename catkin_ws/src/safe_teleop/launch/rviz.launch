<!-- rviz with the shipped config: robot model, head camera, obstacle hulls, controller markers.
     fixed_frame overrides the config's "world" (e.g. base_footprint without the twin). -->
<launch>
  <arg name="config" default="$(find safe_teleop)/config/safe_teleop.rviz"/>
  <arg name="fixed_frame" default="world"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config) -f $(arg fixed_frame)"
        required="false" output="log"/>
</launch>
