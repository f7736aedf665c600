<launch>
  <!-- Two droplet_sph nodes with different scenes under one master, each in its own
       namespace (/a/droplet_sph/..., /b/droplet_sph/...), with its own services,
       dynamic_reconfigure server and output folder.
       roslaunch droplet_sph two_nodes.launch [scene_a:=PATH] [scene_b:=PATH]
       To run one of them on another host, declare it in a <machine> element and name it in
       the include's node (see docs/ros_api.md, "Many nodes"). -->
  <arg name="scene_a" default="$(find droplet_sph)/config/scenes/default.yaml"/>
  <arg name="scene_b" default="$(find droplet_sph)/config/scenes/cap_hysteresis.yaml"/>
  <arg name="output_dir_a" default=""/>
  <arg name="output_dir_b" default=""/>
  <include file="$(find droplet_sph)/launch/droplet_sph.launch">
    <arg name="ns" value="a"/>
    <arg name="scene" value="$(arg scene_a)"/>
    <arg name="output_dir" value="$(arg output_dir_a)"/>
  </include>
  <include file="$(find droplet_sph)/launch/droplet_sph.launch">
    <arg name="ns" value="b"/>
    <arg name="scene" value="$(arg scene_b)"/>
    <arg name="output_dir" value="$(arg output_dir_b)"/>
  </include>
</launch>
