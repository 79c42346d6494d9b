<?xml version="1.0"?>
<!-- So roslaunch and rospack find vireloc_node: installed as share/vireloc/package.xml
     beside lib/vireloc/vireloc_node (the catkin layout), not built with catkin. -->
<package format="2">
  <name>vireloc</name>
  <version>0.1.0</version>
  <description>Visual relocalization for LiDAR-SLAM robots: publishes /initialpose from camera images.</description>
  <maintainer email="vireloc@example.invalid">vireloc developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag_storage</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>topic_tools</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
