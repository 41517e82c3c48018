# Neural oscillators (thesis ch. 9): leaky-integrator networks, the 8-neuron oscillator and its CPG
# (no ODE dependency), and the GSL non-linear oscillator.
add_library(neubot_neural STATIC
  leaky_network.cpp
  leaky_batch.cpp
  oscillator8.cpp
  cpg.cpp
  nonlinear_oscillator.cpp
  kernels.cpp
)
# The inner loops: -ffast-math lets GCC vectorise exp through glibc's libmvec (see kernels.hpp).
set_source_files_properties(kernels.cpp PROPERTIES COMPILE_OPTIONS "-O3;-ffast-math;-Wno-psabi")
target_include_directories(neubot_neural PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(neubot_neural PUBLIC Eigen3::Eigen GSL::gsl)
target_compile_options(neubot_neural PRIVATE -Wall -Wextra)
