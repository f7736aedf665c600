<launch>
  <!-- droplet_sph_node on a scene, optionally with rviz and a rosbag of the node's topics.
       roslaunch droplet_sph droplet_sph.launch [scene:=PATH] [rviz:=true] [record:=PATH.bag] ...
       Every argument is documented (roslaunch's ros-args option lists them); record and
       output_dir default to "none", since roslaunch lists an empty default as required. -->
  <arg name="scene" default="$(find droplet_sph)/config/scenes/default.yaml" doc="the scene file (YAML, docs/scenes.md)"/>
  <arg name="rviz" default="false" doc="start rviz with config/droplet_sph.rviz"/>
  <arg name="record" default="none" doc="a .bag path: record the node's topics and /tf_static there (none: no bag)"/>
  <arg name="exit_at_end" default="false" doc="shut down when the run finishes (its end time or rest)"/>
  <arg name="output_dir" default="none" doc="a folder for run.h5, run.xdmf and summary.json (none: no files)"/>
  <arg name="ns" default="/" doc="a namespace: topics /NS/droplet_sph/..., frame NS/droplet_sph"/>
  <arg name="origin" default="[0, 0, 0]" doc="[x, y, z] of the node's frame in world (two nodes side by side)"/>
  <arg name="use_sim_time" default="false" doc="set /use_sim_time: stamps, rosbag and rviz follow the node's /clock"/>
  <!-- the node's topics by their full names, so that the bag stores /NS/droplet_sph/... -->
  <arg name="topics" value="$(eval ('/' + arg('ns').strip('/') if arg('ns').strip('/') else '') + '/droplet_sph')"/>

  <param if="$(arg use_sim_time)" name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <node pkg="droplet_sph" type="droplet_sph_node" name="droplet_sph" output="screen" required="true">
      <rosparam command="load" file="$(find droplet_sph)/config/node.yaml"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="exit_at_end" value="$(arg exit_at_end)"/>
      <param name="output_dir" value="$(eval '' if arg('output_dir') in ('', 'none') else arg('output_dir'))"/>
      <rosparam param="origin" subst_value="true">$(arg origin)</rosparam>
    </node>

    <node if="$(eval arg('record') not in ('', 'none'))" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg record) /tf_static $(arg topics)/particles $(arg topics)/contact_angle $(arg topics)/spread_factor $(arg topics)/status $(arg topics)/markers"/>

    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find droplet_sph)/config/droplet_sph.rviz"/>
  </group>
</launch>
