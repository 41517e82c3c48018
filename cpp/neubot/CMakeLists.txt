# The neural library has no physics in it and builds on its own (see neural/CMakeLists.txt).
add_subdirectory(neural)

add_library(neubot_core STATIC
  ode_runtime.cpp
  check_spec.cpp
  water.cpp
  cube_module.cpp
  rigid_group.cpp
  obj_mesh.cpp
  mesh_overlap.cpp
  motor.cpp
  magnets.cpp
  propulsion.cpp
  controllers/sine_controller.cpp
  controllers/cpg_controller.cpp
  controllers/sensory_drive.cpp
  controllers/rotation_controller.cpp
  controllers/jet_controller.cpp
  controllers/schedule_controller.cpp
  controllers/homing_controller.cpp
  controllers/scene_controller.cpp
  controllers/make_controller.cpp
  ray_cast.cpp
  sensors.cpp
  docking.cpp
  contact_patch.cpp
  box_lcp.cpp
  tree_step.cpp
  world.cpp
  episode.cpp
)
target_include_directories(neubot_core PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(neubot_core PUBLIC PkgConfig::ODE Eigen3::Eigen neubot_neural)
find_package(Threads REQUIRED)
target_link_libraries(neubot_core PUBLIC Threads::Threads)
target_compile_options(neubot_core PRIVATE -Wall -Wextra)
