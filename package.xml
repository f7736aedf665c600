<?xml version="1.0"?>
<package format="2">
  <name>droplet_sph</name>
  <version>0.1.0</version>
  <description>Live 2D multiphase SPH simulation of liquid drops on walls with an imposed
    static or dynamic contact angle (Farrokhpanah, Samareh and Mostaghimi), streamed to ROS.
    The numeric core is a ROS-independent library.</description>
  <maintainer email="dev@droplet-sph.invalid">droplet_sph developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>eigen</depend>
  <depend>hdf5</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosbag</test_depend>
</package>
