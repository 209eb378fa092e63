# ros: ROS 2's message types and their CDR encoding, as ROS 2 puts them on
# DDS and in rosbag2's MCAP files (the standard library only): the runtime's
# DDS bridge and the experiment's MCAP log both speak it.
add_library(leggo_ros ros_messages.cpp ros_message_definitions.cpp)
target_include_directories(leggo_ros PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_ros PRIVATE leggo_warnings)
