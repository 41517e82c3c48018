// The inverse of a symmetric definite 6x6 matrix, positive or negative, as the tree step needs it for
// each block of its factorisation (tree_step.hpp): a body's block is positive definite, a joint's
// negative definite.
#pragma once

#include <Eigen/Dense>

namespace neubot {

// M = A^-1 for A symmetric (its upper triangle is read) and definite of `sign` (+1 positive, -1
// negative), by the sweep operator (Goodnight, "A tutorial on the SWEEP operator", 1979) in its
// symmetric form: sweeping pivot k of S sets s_ij -= s_ik s_kj / s_kk, s_ik = s_ki = s_ik / s_kk and s_kk =
// -1 / s_kk, and sweeping every pivot of S gives -S^-1, so sweeping -A gives A^-1. Every pivot is a Schur
// complement's diagonal, so of one sign for a definite matrix and no pivoting is needed; the matrix
// stays symmetric and only its upper triangle is updated: half of Gauss-Jordan's rank-one updates, and M
// exactly symmetric. False, with M unspecified, where a pivot has the wrong sign or is 0: not definite,
// to rounding.
namespace detail {

// Pivot K of the sweep, on the upper triangle s[i][j], i <= j: K a constant, so that every loop unrolls
// and the tests of i and j against K vanish.
template <int K>
inline bool sweep_pivot(double (&s)[6][6], double sign) {
    const double d = s[K][K];
    if (!(sign * d < 0)) return false;  // the pivots of -A have the sign opposite to A's
    const double inv = 1.0 / d;
    double r[6], q[6];  // row K (s_Kj), and over the pivot
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        r[j] = j < K ? s[j][K] : s[K][j];
        q[j] = r[j] * inv;
    }
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
        for (int j = i; j < 6; ++j)
            if (i != K && j != K) s[i][j] -= r[i] * q[j];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        if (j < K) s[j][K] = q[j];
        if (j > K) s[K][j] = q[j];
    }
    s[K][K] = -inv;
    return true;
}

}  // namespace detail

inline bool definite_inverse(const Eigen::Matrix<double, 6, 6>& A, double sign, Eigen::Matrix<double, 6, 6>& M) {
    double s[6][6];
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
        for (int j = i; j < 6; ++j) s[i][j] = -A(i, j);
    if (!(detail::sweep_pivot<0>(s, sign) && detail::sweep_pivot<1>(s, sign) && detail::sweep_pivot<2>(s, sign) &&
          detail::sweep_pivot<3>(s, sign) && detail::sweep_pivot<4>(s, sign) && detail::sweep_pivot<5>(s, sign)))
        return false;
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
        for (int j = i; j < 6; ++j) M(i, j) = M(j, i) = s[i][j];
    return true;
}

}  // namespace neubot
