# Sim layer: the MuJoCo plant, terrains, scenarios and runs. Depends on the
# core and the config layer, never the reverse.
find_package(mujoco REQUIRED)
add_library(leggo_sim
  sea_actuator.cpp
  terrain.cpp
  model_builder.cpp
  simulator.cpp)
target_include_directories(leggo_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(leggo_sim PUBLIC leggo_control leggo_config leggo_model mujoco::mujoco PRIVATE leggo_warnings)
