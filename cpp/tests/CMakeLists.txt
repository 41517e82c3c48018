# GoogleTest suite, run by ctest from scripts/test.sh.
include(GoogleTest)

add_executable(test_physics
  test_water.cpp
  test_world.cpp
  test_rigid_group.cpp
  test_obj_mesh.cpp
  test_check_spec.cpp
  test_magnets.cpp
  test_sensory_drive.cpp
  test_sensors.cpp
  test_motor.cpp
  test_contact_patch.cpp
  test_box_lcp.cpp
  test_definite_inverse.cpp
)
target_link_libraries(test_physics PRIVATE neubot_core GTest::gtest_main)
if(NEUBOT_SANITIZE)
  gtest_discover_tests(test_physics PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  gtest_discover_tests(test_physics)
endif()

add_subdirectory(neural)
