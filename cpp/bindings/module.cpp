// The extension module neubot._core: each bind_* file registers one part of the C++ library.
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_physics(py::module_& m);
void bind_neural(py::module_& m);

PYBIND11_MODULE(_core, m) {
    m.doc() = "neubot C++ core: physics episodes and neural oscillators";
    // Neural first: the physics specs hold neural types (CpgSpec's couplings), and a signature names
    // only the types registered before it (else the stub and help() show raw C++ names).
    bind_neural(m);
    bind_physics(m);
}
