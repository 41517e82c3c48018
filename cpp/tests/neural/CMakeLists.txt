# GoogleTest suite of the neural library (no physics needed).
add_executable(test_neural
  test_leaky_network.cpp
  test_leaky_batch.cpp
  test_oscillator8.cpp
  test_cpg.cpp
  test_nonlinear_oscillator.cpp
  test_kernels.cpp
)
target_link_libraries(test_neural PRIVATE neubot_neural GTest::gtest_main)
gtest_discover_tests(test_neural)
