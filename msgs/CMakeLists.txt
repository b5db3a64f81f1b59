cmake_minimum_required(VERSION 3.8)
project(foraging_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/FootBotSensors.msg"
  "msg/WheelVelocities.msg"
  "msg/EpisodeStatus.msg"
  "msg/GenerationStats.msg"
  "msg/EpisodeTask.msg"
  "msg/EvaluationBatch.msg"
  "msg/EvaluationResults.msg"
  "msg/WorkerStatus.msg"
  DEPENDENCIES builtin_interfaces std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
