#include "neubot/neural/nonlinear_oscillator.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace neubot {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("NonlinearOscillators: " + what);
}

bool all_finite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

int rhs(double, const double y[], double dydt[], void* params) {
    static_cast<const NonlinearOscillators*>(params)->derivative(y, dydt);
    return GSL_SUCCESS;
}

// GSL's default handler aborts the process; errors are reported through return codes instead.
struct QuietGsl {
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    ~QuietGsl() { gsl_set_error_handler(previous); }
};

}  // namespace

NonlinearOscillators::NonlinearOscillators(double tau, double alpha, std::vector<double> energy, std::vector<double> a,
                                           std::vector<double> b)
    : n_(int(energy.size())), tau_(tau), alpha_(alpha), energy_(std::move(energy)), a_(std::move(a)), b_(std::move(b)) {
    require(n_ > 0, "at least one oscillator is needed");
    require(std::isfinite(tau_) && tau_ > 0.0, "tau must be finite and > 0");
    require(std::isfinite(alpha_), "alpha must be finite");
    for (double e : energy_) require(std::isfinite(e) && e > 0.0, "every energy E must be finite and > 0");
    const std::size_t nn = std::size_t(n_) * n_;
    require(a_.size() == nn && b_.size() == nn, "couplings a and b must be n x n");
    require(all_finite(a_) && all_finite(b_), "couplings must be finite");
}

void NonlinearOscillators::derivative(const double* y, double* dy) const {
    const double* x = y;
    const double* v = y + n_;
    const double inv_tau = 1.0 / tau_;
    for (int i = 0; i < n_; ++i) {
        double coupling = 0.0;
        for (int j = 0; j < n_; ++j) coupling += a_[i * n_ + j] * x[j] + b_[i * n_ + j] * v[j];
        const double e = energy_[i];
        dy[n_ + i] = (-alpha_ * (x[i] * x[i] + v[i] * v[i] - e) / e * v[i] - x[i] + coupling) * inv_tau;
        dy[i] = v[i] * inv_tau;
    }
}

std::vector<double> NonlinearOscillators::simulate(const std::vector<double>& x, const std::vector<double>& v,
                                                   double duration, double every, double rel_tol,
                                                   double abs_tol) const {
    require(int(x.size()) == n_ && int(v.size()) == n_, "initial x and v need one value per oscillator");
    require(all_finite(x) && all_finite(v), "initial state must be finite");
    require(std::isfinite(duration) && duration >= 0.0, "duration must be finite and >= 0");
    require(std::isfinite(every) && every > 0.0, "the sampling interval must be finite and > 0");
    require(rel_tol > 0.0 && abs_tol > 0.0, "tolerances must be > 0");
    QuietGsl quiet;
    gsl_odeiv2_system sys{rhs, nullptr, std::size_t(2 * n_), const_cast<NonlinearOscillators*>(this)};
    std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver(
        gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, std::min(1e-3, every), abs_tol, rel_tol),
        &gsl_odeiv2_driver_free);
    if (!driver) throw std::runtime_error("NonlinearOscillators: GSL could not allocate the driver");
    std::vector<double> y(x);
    y.insert(y.end(), v.begin(), v.end());
    const long samples = long(std::floor(duration / every + 1e-9));
    std::vector<double> out;
    out.reserve(std::size_t(samples + 1) * n_);
    out.insert(out.end(), y.begin(), y.begin() + n_);
    double t = 0.0;
    for (long s = 1; s <= samples; ++s) {
        const int status = gsl_odeiv2_driver_apply(driver.get(), &t, s * every, y.data());
        if (status != GSL_SUCCESS)
            throw std::runtime_error(std::string("NonlinearOscillators: GSL integration failed: ") +
                                     gsl_strerror(status));
        out.insert(out.end(), y.begin(), y.begin() + n_);
    }
    return out;
}

}  // namespace neubot
