<launch>
  <!-- droplet_sph_node on a scene, optionally with rviz and a rosbag of all node topics.
       roslaunch droplet_sph droplet_sph.launch [scene:=PATH] [rviz:=true] [record:=PATH.bag]
                                                [exit_at_end:=true] [output_dir:=DIR] [ns:=NAME]
       ns puts the node (and its recorder) in a namespace: topics /NAME/droplet_sph/...; two
       nodes with different scenes under one master: see launch/two_nodes.launch. -->
  <arg name="scene" default="$(find droplet_sph)/config/scenes/default.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default=""/>
  <arg name="exit_at_end" default="false"/>
  <arg name="output_dir" default=""/>
  <arg name="ns" default="/"/>
  <!-- the node's topics by their full names, so that the bag stores /NS/droplet_sph/... -->
  <arg name="topics" value="$(eval ('/' + arg('ns').strip('/') if arg('ns').strip('/') else '') + '/droplet_sph')"/>

  <group ns="$(arg ns)">
    <node pkg="droplet_sph" type="droplet_sph_node" name="droplet_sph" output="screen" required="true">
      <rosparam command="load" file="$(find droplet_sph)/config/node.yaml"/>
      <param name="scene" value="$(arg scene)"/>
      <param name="exit_at_end" value="$(arg exit_at_end)"/>
      <param name="output_dir" value="$(arg output_dir)"/>
    </node>

    <node if="$(eval arg('record') != '')" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg record) $(arg topics)/particles $(arg topics)/contact_angle $(arg topics)/spread_factor $(arg topics)/status $(arg topics)/markers"/>

    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find droplet_sph)/config/droplet_sph.rviz"/>
  </group>
</launch>
