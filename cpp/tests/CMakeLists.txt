# GoogleTest suite, run by ctest from scripts/test.sh.
include(GoogleTest)

add_executable(test_physics
  test_water.cpp
  test_world.cpp
  test_obj_mesh.cpp
  test_check_spec.cpp
)
target_link_libraries(test_physics PRIVATE neubot_core GTest::gtest_main)
gtest_discover_tests(test_physics)

add_subdirectory(neural)
