<!--
  A post-evaluation trial of a specialist team of S = 2 in lockstep, for users
  with ROS 2 (after `colcon build` of msgs/ as foraging_msgs and with our binaries
  on PATH, e.g. `cargo install path=sim_node` / `path=controller_node`):

    ros2 launch launch_scripts/trial.launch.xml dropper:=d.json collector:=c.json seed:=3

  For a homogeneous team give the same genome twice. XML launch files cannot loop;
  for other team sizes, copy a controller group per robot or use trial.sh.
  The simulator exits at the end of the episode and the launch shuts down with it.
-->
<launch>
  <arg name="dropper" description="genome file of robot 0 (the dropper)"/>
  <arg name="collector" description="genome file of robot 1 (the collector)"/>
  <arg name="seed" default="0" description="seed of the trial"/>
  <arg name="ticks" default="600" description="control ticks (10 per second)"/>
  <arg name="mode" default="lockstep" description="lockstep or free-run"/>
  <arg name="bag" default="trial.mcap" description="recording of the trial"/>

  <executable cmd="controller_node --genome $(var dropper) --ros-args -r __ns:=/footbot_0"
              name="controller_0" output="screen"/>
  <executable cmd="controller_node --genome $(var collector) --ros-args -r __ns:=/footbot_1"
              name="controller_1" output="screen"/>
  <executable cmd="sim_node --robots 2 --seed $(var seed) --ticks $(var ticks) --mode $(var mode) --bag $(var bag)"
              name="sim" output="screen" on_exit="shutdown"/>
</launch>
