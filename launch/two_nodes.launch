<launch>
  <!-- Two droplet_sph nodes with different scenes under one master, each in its own
       namespace (/a/droplet_sph/..., /b/droplet_sph/...), with its own services,
       dynamic_reconfigure server, output folder and frame (a/droplet_sph, b/droplet_sph:
       b's drawn 1.5 m beside a's in world).
       roslaunch droplet_sph two_nodes.launch [scene_a:=PATH] [scene_b:=PATH]
       To run one of them on another host, declare it in a <machine> element and name it in
       the include's node (see docs/ros_api.md, "Many nodes"). -->
  <arg name="scene_a" default="$(find droplet_sph)/config/scenes/default.yaml" doc="node a's scene"/>
  <arg name="scene_b" default="$(find droplet_sph)/config/scenes/cap_hysteresis.yaml" doc="node b's scene"/>
  <arg name="output_dir_a" default="none" doc="node a's output folder (none: no files)"/>
  <arg name="output_dir_b" default="none" doc="node b's output folder (none: no files)"/>
  <include file="$(find droplet_sph)/launch/droplet_sph.launch">
    <arg name="ns" value="a"/>
    <arg name="scene" value="$(arg scene_a)"/>
    <arg name="output_dir" value="$(arg output_dir_a)"/>
  </include>
  <include file="$(find droplet_sph)/launch/droplet_sph.launch">
    <arg name="ns" value="b"/>
    <arg name="scene" value="$(arg scene_b)"/>
    <arg name="output_dir" value="$(arg output_dir_b)"/>
    <arg name="origin" value="[1.5, 0, 0]"/>
  </include>
</launch>
