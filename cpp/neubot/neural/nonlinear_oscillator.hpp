// Coupled amplitude-controlled non-linear oscillators (thesis ch. 9.1, after Ijspeert's models [4][30]):
//   tau v_i' = -alpha (x_i^2 + v_i^2 - E_i) / E_i * v_i - x_i + sum_j (a_ij x_j + b_ij v_j)
//   tau x_i' = v_i
// Uncoupled, each converges to a limit cycle x^2 + v^2 = E_i (amplitude sqrt(E_i), angular frequency 1/tau).
// Integrated with GSL's adaptive embedded Runge-Kutta Prince-Dormand 8(9) (gsl_odeiv2 rk8pd).
#pragma once

#include <vector>

namespace neubot {

class NonlinearOscillators {
public:
    // a and b are n x n row-major (a[i*n + j] = a_ij). Throws std::invalid_argument on bad sizes,
    // non-positive tau or energies, non-finite values.
    NonlinearOscillators(double tau, double alpha, std::vector<double> energy, std::vector<double> a,
                         std::vector<double> b);

    int size() const { return n_; }
    double tau() const { return tau_; }
    double alpha() const { return alpha_; }
    const std::vector<double>& energy() const { return energy_; }
    const std::vector<double>& a() const { return a_; }
    const std::vector<double>& b() const { return b_; }

    // Integrates from state (x, v) and returns x at t = 0, every, 2*every, ... <= duration:
    // samples x n row-major. Throws std::runtime_error if GSL fails (e.g. the step size underflows).
    std::vector<double> simulate(const std::vector<double>& x, const std::vector<double>& v, double duration,
                                 double every, double rel_tol = 1e-8, double abs_tol = 1e-10) const;

    // Right-hand side for GSL: y = (x_0..x_{n-1}, v_0..v_{n-1}).
    void derivative(const double* y, double* dy) const;

private:
    int n_;
    double tau_, alpha_;
    std::vector<double> energy_, a_, b_;
};

}  // namespace neubot
