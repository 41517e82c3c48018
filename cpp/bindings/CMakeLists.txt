# pybind11 only: conversions between Python and the plain C++ structs, no logic.
pybind11_add_module(_core MODULE
  module.cpp
  bind_physics.cpp
  bind_neural.cpp
)
target_link_libraries(_core PRIVATE neubot_core)
install(TARGETS _core DESTINATION neubot)
