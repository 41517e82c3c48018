// Python bindings of the neural library: NumPy <-> std::vector conversions only. Every simulation runs on a
// copy of the network with the GIL released, so Python-side networks are immutable models.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>

#include "neubot/neural/cpg.hpp"
#include "neubot/neural/leaky_batch.hpp"
#include "neubot/neural/leaky_network.hpp"
#include "neubot/neural/nonlinear_oscillator.hpp"
#include "neubot/neural/oscillator8.hpp"

namespace py = pybind11;
using neubot::Cpg;
using neubot::CpgCoupling;
using neubot::LeakyNetwork;
using neubot::NonlinearOscillators;
namespace osc8 = neubot::oscillator8;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> flat(const Array& a, int ndim, const char* name) {
    if (a.ndim() != ndim)
        throw py::value_error(std::string(name) + " must be a " + std::to_string(ndim) + "-d array, got " +
                              std::to_string(a.ndim()) + "-d");
    return std::vector<double>(a.data(), a.data() + a.size());
}

std::vector<double> levels(const Array& a) {  // a scalar or a 1-d array
    if (a.ndim() > 1) throw py::value_error("drive must be a number or a 1-d array of levels");
    return std::vector<double>(a.data(), a.data() + a.size());
}

py::array_t<double> matrix(std::vector<double> v, py::ssize_t rows, py::ssize_t cols) {
    py::array_t<double> out({rows, cols});
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

py::array_t<double> to_array(const std::vector<double>& v) {
    py::array_t<double> out(py::ssize_t(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

LeakyNetwork make_network(const Array& tau, const Array& bias, const Array& weights, const Array& drive_weights,
                          const py::object& motoneurons) {
    const auto t = flat(tau, 1, "tau");
    const py::ssize_t n = py::ssize_t(t.size());
    if (weights.ndim() != 2 || weights.shape(0) != n || weights.shape(1) != n)
        throw py::value_error("weights must have shape (" + std::to_string(n) + ", " + std::to_string(n) + ")");
    if (drive_weights.ndim() != 2 || drive_weights.shape(0) != n)
        throw py::value_error("drive_weights must have shape (" + std::to_string(n) + ", n_drive)");
    LeakyNetwork net(t, flat(bias, 1, "bias"), flat(weights, 2, "weights"), flat(drive_weights, 2, "drive_weights"),
                     int(drive_weights.shape(1)));
    if (!motoneurons.is_none()) {
        auto pair = motoneurons.cast<std::pair<int, int>>();
        net.set_motoneurons(pair.first, pair.second);
    }
    return net;
}

py::object motoneurons_of(const LeakyNetwork& net) {
    if (net.motor_left() < 0) return py::none();
    return py::make_tuple(net.motor_left(), net.motor_right());
}

// A copy of `self` started with `drive` and `initial` (None: the seeded asymmetry), run by `record` (one
// of LeakyNetwork's recorders) with the GIL released.
template <class Record>
std::vector<double> recorded(const LeakyNetwork& self, const Array& drive, const py::object& initial,
                             std::uint64_t seed, Record record) {
    const std::vector<double> start =
        initial.is_none() ? std::vector<double>{} : flat(initial.cast<Array>(), 1, "initial");
    LeakyNetwork run = self.started(levels(drive), start, seed);
    py::gil_scoped_release release;
    return record(run);
}

}  // namespace

void bind_neural(py::module_& m) {
    py::class_<LeakyNetwork>(m, "LeakyNetwork", R"doc(
Leaky-integrator neural network (thesis ch. 9.2.1), integrated in C++ with fixed-step RK4:
    tau_i dm_i/dt = -m_i + sum_j weights[i, j] x_j + sum_k drive_weights[i, k] drive_k
    x_i = 1 / (1 + exp(-(m_i + bias_i)))
tau in seconds (> 0), weights[i, j] is the synapse j -> i, drive_weights has one column per tonic input.
motoneurons = (left, right) names the pair whose rate difference is the output (None: no output).)doc")
        .def(py::init(&make_network), py::arg("tau"), py::arg("bias"), py::arg("weights"), py::arg("drive_weights"),
             py::arg("motoneurons") = py::none())
        .def_property_readonly("size", &LeakyNetwork::size)
        .def_property_readonly("drive_size", &LeakyNetwork::drive_size)
        .def_property_readonly("tau", [](const LeakyNetwork& n) { return to_array(n.tau()); })
        .def_property_readonly("bias", [](const LeakyNetwork& n) { return to_array(n.bias()); })
        .def_property_readonly("weights",
                               [](const LeakyNetwork& n) { return matrix(n.dense_weights(), n.size(), n.size()); })
        .def_property_readonly(
            "drive_weights", [](const LeakyNetwork& n) { return matrix(n.drive_weights(), n.size(), n.drive_size()); })
        .def_property_readonly("connection_count", &LeakyNetwork::connection_count)
        .def_property_readonly("motoneurons", &motoneurons_of)
        .def_readonly_static("default_dt", &LeakyNetwork::kDefaultDt)
        .def(
            "simulate",
            [](const LeakyNetwork& self, const Array& drive, double duration, double dt, int every,
               const py::object& initial, std::uint64_t seed) {
                std::vector<double> x = recorded(self, drive, initial, seed,
                                                 [&](LeakyNetwork& run) { return run.record(duration, dt, every); });
                const auto rows = py::ssize_t(x.size() / self.size());  // before x is moved from
                return matrix(std::move(x), rows, self.size());
            },
            py::arg("drive"), py::arg("duration"), py::arg("dt") = LeakyNetwork::kDefaultDt, py::arg("every") = 1,
            py::arg("initial") = py::none(), py::arg("seed") = 1,
            R"doc(Firing rates x, shape (samples, size), every `every` steps of dt from t = 0 to duration.
drive: one level for all tonic inputs or one per input. initial: membrane potentials at t = 0; by default a
small asymmetry drawn from `seed` (a symmetric network started exactly symmetric never leaves that state).)doc")
        .def(
            "simulate_output",
            [](const LeakyNetwork& self, const Array& drive, double duration, double dt, int every,
               const py::object& initial, std::uint64_t seed) {
                return to_array(recorded(self, drive, initial, seed,
                                         [&](LeakyNetwork& run) { return run.record_output(duration, dt, every); }));
            },
            py::arg("drive"), py::arg("duration"), py::arg("dt") = LeakyNetwork::kDefaultDt, py::arg("every") = 1,
            py::arg("initial") = py::none(), py::arg("seed") = 1,
            "Motoneuron output x(left) - x(right) with the same sampling as simulate().")
        .def(
            "simulate_outputs",
            [](const LeakyNetwork& self, const Array& drives, double duration, double dt, int every,
               std::uint64_t seed) {
                if (drives.ndim() != 1 && drives.ndim() != 2)
                    throw py::value_error("drives must be 1-d (one level per run) or 2-d (runs x drive inputs)");
                const py::ssize_t lanes = drives.shape(0), width = drives.ndim() == 2 ? drives.shape(1) : 1;
                if (lanes < 1) throw py::value_error("drives must hold at least one run");
                const std::vector<double> rows_of_levels(drives.data(), drives.data() + drives.size());
                std::vector<double> out;
                {
                    py::gil_scoped_release release;
                    out = neubot::batch_outputs(self, rows_of_levels, int(width), duration, dt, every, seed);
                }
                const auto rows = py::ssize_t(out.size() / lanes);  // before out is moved from
                return matrix(std::move(out), rows, lanes);
            },
            py::arg("drives"), py::arg("duration"), py::arg("dt") = LeakyNetwork::kDefaultDt, py::arg("every") = 1,
            py::arg("seed") = 1,
            R"doc(Outputs of several runs at once, shape (samples, runs): run r has drive drives[r] (a level for
all inputs, or a row of levels) and the start simulate(seed=seed) has. The runs advance in lockstep, which
vectorises; each equals the single run to ~1e-14.)doc")
        .def(py::pickle(
            [](const LeakyNetwork& n) {
                return py::make_tuple(to_array(n.tau()), to_array(n.bias()),
                                      matrix(n.dense_weights(), n.size(), n.size()),
                                      matrix(n.drive_weights(), n.size(), n.drive_size()), motoneurons_of(n));
            },
            [](const py::tuple& s) {
                if (s.size() != 5) throw py::value_error("invalid LeakyNetwork pickle state");
                return make_network(s[0].cast<Array>(), s[1].cast<Array>(), s[2].cast<Array>(), s[3].cast<Array>(),
                                    s[4]);
            }))
        .def("__repr__", [](const LeakyNetwork& n) {
            return "LeakyNetwork(size=" + std::to_string(n.size()) + ", drives=" + std::to_string(n.drive_size()) +
                   ", connections=" + std::to_string(n.connection_count()) + ")";
        });

    auto o8 = m.def_submodule("oscillator8", "The symmetric 8-neuron oscillator of thesis ch. 9.2.3 (43 genes).");
    o8.attr("NEURONS") = osc8::kNeurons;
    o8.attr("GENES") = osc8::kGenes;
    o8.attr("MOTOR_LEFT") = osc8::kMotorLeft;
    o8.attr("MOTOR_RIGHT") = osc8::kMotorRight;
    o8.def("lower_bounds", [] {
        auto b = osc8::lower_bounds();
        return to_array({b.begin(), b.end()});
    });
    o8.def("upper_bounds", [] {
        auto b = osc8::upper_bounds();
        return to_array({b.begin(), b.end()});
    });
    o8.def("weight_genes", [] {
        auto w = osc8::weight_genes();
        return std::vector<bool>(w.begin(), w.end());
    });
    o8.def("thesis_best_genes", [] {
        auto g = osc8::thesis_best_genes();
        return to_array({g.begin(), g.end()});
    });
    o8.def(
        "decode",
        [](const Array& genes) {
            auto g = flat(genes, 1, "genes");
            if (g.size() != std::size_t(osc8::kGenes))
                throw py::value_error("an oscillator genome has 43 genes, got " + std::to_string(g.size()));
            std::array<double, osc8::kGenes> a;
            std::copy(g.begin(), g.end(), a.begin());
            return osc8::decode(a);
        },
        py::arg("genes"));

    py::class_<CpgCoupling>(m, "CpgCoupling")
        .def(py::init<int, int, int, int, double>(), py::arg("from_osc"), py::arg("source"), py::arg("to_osc"),
             py::arg("target"), py::arg("weight"))
        .def_readonly("from_osc", &CpgCoupling::from_osc)
        .def_readonly("source", &CpgCoupling::source)
        .def_readonly("to_osc", &CpgCoupling::to_osc)
        .def_readonly("target", &CpgCoupling::target)
        .def_readonly("weight", &CpgCoupling::weight);

    py::class_<Cpg>(m, "Cpg",
                    "Coupled copies of one oscillator, stepped like the physics controller does (C++ neubot::Cpg).")
        .def(py::init<const LeakyNetwork&, int, const std::vector<CpgCoupling>&, int, int, double>(), py::arg("unit"),
             py::arg("count"), py::arg("couplings") = std::vector<CpgCoupling>{},
             py::arg("motor_left") = osc8::kMotorLeft, py::arg("motor_right") = osc8::kMotorRight,
             py::arg("dt") = LeakyNetwork::kDefaultDt)
        .def_static("projection", &Cpg::projection, py::arg("unit"), py::arg("from_osc"), py::arg("to_osc"),
                    py::arg("source"), py::arg("target"))
        .def_property_readonly("count", &Cpg::count)
        .def_property_readonly("network", &Cpg::network)
        .def(
            "set_drive", [](Cpg& c, int osc, const Array& d) { c.set_drive(osc, levels(d)); }, py::arg("osc"),
            py::arg("drive"))
        .def(
            "set_drive_all", [](Cpg& c, const Array& d) { c.set_drive_all(levels(d)); }, py::arg("drive"))
        .def("reset", &Cpg::reset, py::arg("seed"))
        .def("step", &Cpg::step, py::arg("dt"))
        .def("outputs", [](const Cpg& c) {
            std::vector<double> out(c.count());
            c.outputs(out.data());
            return to_array(out);
        });

    py::class_<NonlinearOscillators>(m, "NonlinearOscillators", R"doc(
Coupled amplitude-controlled oscillators of thesis ch. 9.1, integrated by GSL (rk8pd, adaptive):
    tau v_i' = -alpha (x_i^2 + v_i^2 - E_i) / E_i v_i - x_i + sum_j (a[i, j] x_j + b[i, j] v_j),  tau x_i' = v_i)doc")
        .def(py::init([](double tau, double alpha, const Array& energy, const Array& a, const Array& b) {
                 return NonlinearOscillators(tau, alpha, flat(energy, 1, "energy"), flat(a, 2, "a"), flat(b, 2, "b"));
             }),
             py::arg("tau"), py::arg("alpha"), py::arg("energy"), py::arg("a"), py::arg("b"))
        .def_property_readonly("size", &NonlinearOscillators::size)
        .def_property_readonly("tau", &NonlinearOscillators::tau)
        .def_property_readonly("alpha", &NonlinearOscillators::alpha)
        .def_property_readonly("energy", [](const NonlinearOscillators& o) { return to_array(o.energy()); })
        .def_property_readonly("a", [](const NonlinearOscillators& o) { return matrix(o.a(), o.size(), o.size()); })
        .def_property_readonly("b", [](const NonlinearOscillators& o) { return matrix(o.b(), o.size(), o.size()); })
        .def(
            "simulate",
            [](const NonlinearOscillators& o, const Array& x, const Array& v, double duration, double every,
               double rtol, double atol) {
                auto xs = flat(x, 1, "x"), vs = flat(v, 1, "v");
                std::vector<double> out;
                {
                    py::gil_scoped_release release;
                    out = o.simulate(xs, vs, duration, every, rtol, atol);
                }
                const auto rows = py::ssize_t(out.size() / o.size());  // before out is moved from
                return matrix(std::move(out), rows, o.size());
            },
            py::arg("x"), py::arg("v"), py::arg("duration"), py::arg("every"), py::arg("rtol") = 1e-8,
            py::arg("atol") = 1e-10, "x sampled every `every` s from t = 0: shape (samples, size).")
        .def(py::pickle(
            [](const NonlinearOscillators& o) {
                return py::make_tuple(o.tau(), o.alpha(), to_array(o.energy()), matrix(o.a(), o.size(), o.size()),
                                      matrix(o.b(), o.size(), o.size()));
            },
            [](const py::tuple& s) {
                if (s.size() != 5) throw py::value_error("invalid NonlinearOscillators pickle state");
                return NonlinearOscillators(s[0].cast<double>(), s[1].cast<double>(),
                                            flat(s[2].cast<Array>(), 1, "energy"), flat(s[3].cast<Array>(), 2, "a"),
                                            flat(s[4].cast<Array>(), 2, "b"));
            }));
}
