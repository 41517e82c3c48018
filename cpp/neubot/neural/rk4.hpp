// Classical fourth-order Runge-Kutta step, shared by the single network and the lockstep batch.
#pragma once

namespace neubot::detail {

// y += h/6 (k1 + 2 k2 + 2 k3 + k4) with f(y, dy) the derivative; k1..k4, tmp are scratch of `size` doubles.
template <class Derivative>
inline void rk4_step(double* y, int size, double h, double* k1, double* k2, double* k3, double* k4, double* tmp,
                     const Derivative& f) {
    f(y, k1);
    for (int i = 0; i < size; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
    f(tmp, k2);
    for (int i = 0; i < size; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
    f(tmp, k3);
    for (int i = 0; i < size; ++i) tmp[i] = y[i] + h * k3[i];
    f(tmp, k4);
    const double h6 = h / 6.0;
    for (int i = 0; i < size; ++i) y[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

}  // namespace neubot::detail
