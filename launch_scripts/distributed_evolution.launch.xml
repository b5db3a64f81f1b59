<!--
  Distributed evolution for users with ROS 2: two sim_node workers and the
  evolution node on one experiment (the XML twin of distributed_evolution.sh).

    ros2 launch launch_scripts/distributed_evolution.launch.xml experiment:=experiments/small.toml

  The binaries are cargo's, not ament packages: build the release profile and
  put target/release on PATH. More workers: copy a worker line with a new name;
  workers on other machines join by starting sim_node in worker mode on the same
  ROS_DOMAIN_ID.
-->
<launch>
  <arg name="experiment" description="experiment file (TOML)"/>
  <arg name="threads" default="1" description="episode threads per worker"/>

  <executable name="sim_worker_0" output="screen"
              cmd="sim_node --worker --name sim_worker_0 --threads $(var threads)"/>
  <executable name="sim_worker_1" output="screen"
              cmd="sim_node --worker --name sim_worker_1 --threads $(var threads)"/>

  <!-- When evolution ends, shut the whole launch down (the workers with it). -->
  <executable name="evolution_node" output="screen" on_exit="shutdown"
              cmd="evolution_node evolve $(var experiment) --workers dds"/>
</launch>
