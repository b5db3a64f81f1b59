<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The crate as a colcon package: built by colcon-ros-cargo with cargo-ament-build
     into install/controller_node/lib/controller_node/ (see msgs/README.md, "For ROS 2 users"). -->
<package format="3">
  <name>controller_node</name>
  <version>0.1.0</version>
  <description>One foot-bot's neural controller (60-8-2 ANN) and the genome file format; binary: the controller ROS 2 node.</description>
  <maintainer email="foraging@example.org">Foraging maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- ROS tools need the interface package to decode our topics. -->
  <exec_depend>foraging_msgs</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
