<!-- vireloc_node with its parameters (ros/node/node_parameters.hpp). For a forward and an
     upward camera on a robot whose localizer listens on /initialpose:
       roslaunch vireloc vireloc.launch map:=/path/office.vmap
         camera_topics:=/forward/image_raw,/upward/image_raw
     With a recorded bag, set use_sim_time:=true and let rosbag play publish its clock
     (its clock option; an XML comment cannot spell two dashes). -->
<launch>
  <arg name="map" />
  <arg name="camera_topics" default="/camera/image_raw" />
  <arg name="camera_info_topics" default="" />
  <arg name="detections_topics" default="" />
  <arg name="vocabulary" default="" />
  <arg name="base_frame" default="base_link" />
  <arg name="map_frame" default="map" />
  <arg name="lost_topic" default="/vireloc/lost" />
  <arg name="top_k" default="5" />
  <arg name="upright_objects" default="false" />
  <arg name="min_credibility" default="0.0" />
  <arg name="use_sim_time" default="false" />

  <param name="/use_sim_time" value="$(arg use_sim_time)" />
  <node pkg="vireloc" type="vireloc_node" name="vireloc_node" output="screen" required="true">
    <param name="map" value="$(arg map)" />
    <param name="camera_topics" value="$(arg camera_topics)" />
    <param name="camera_info_topics" value="$(arg camera_info_topics)" />
    <param name="detections_topics" value="$(arg detections_topics)" />
    <param name="vocabulary" value="$(arg vocabulary)" />
    <param name="base_frame" value="$(arg base_frame)" />
    <param name="map_frame" value="$(arg map_frame)" />
    <param name="lost_topic" value="$(arg lost_topic)" />
    <param name="top_k" value="$(arg top_k)" type="int" />
    <param name="upright_objects" value="$(arg upright_objects)" type="bool" />
    <param name="min_credibility" value="$(arg min_credibility)" type="double" />
  </node>
</launch>
