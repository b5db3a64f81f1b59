<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The crate as a colcon package: built by colcon-ros-cargo with cargo-ament-build
     into install/evolution_node/lib/evolution_node/ (see msgs/README.md, "For ROS 2 users"). -->
<package format="3">
  <name>evolution_node</name>
  <version>0.1.0</version>
  <description>The evolution ROS 2 node: the experiment command line (evolve, post-evaluate, report, Slurm, bags), the DDS worker pool that evaluates generations on sim_node workers, and bag play and record over DDS.</description>
  <maintainer email="foraging@example.org">Foraging maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- ROS tools need the interface package to decode our topics. -->
  <exec_depend>foraging_msgs</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
