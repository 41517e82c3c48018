#include "neubot/box_lcp.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace neubot {
namespace {

constexpr int kGuessSweeps = 10;      // sweeps before the first exact solve
constexpr int kPivots = 50;           // exact solves before giving up on them
constexpr int kSweeps = 5000;         // the fallback's sweeps at most
constexpr double kTolerance = 1e-13;  // relative, on w and on the sweeps' steps

enum class At { lo, hi, free };

// Sweeps of projected Gauss-Seidel from x; returns whether a sweep moved nothing by more than the
// tolerance.
bool sweep(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
           Eigen::VectorXd& x, int sweeps) {
    for (int k = 0; k < sweeps; ++k) {
        double moved = 0, largest = 0;
        for (int i = 0; i < x.size(); ++i) {
            // A is symmetric: its column, contiguous, is its row.
            const double next = std::clamp(x[i] + (b[i] - A.col(i).dot(x)) / A(i, i), lo[i], hi[i]);
            moved = std::max(moved, std::abs(next - x[i]));
            largest = std::max(largest, std::abs(next));
            x[i] = next;
        }
        if (moved <= kTolerance * largest) return true;
    }
    return false;
}

}  // namespace

void solve_box_lcp(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                   const Eigen::VectorXd& hi, Eigen::VectorXd& x) {
    const int m = static_cast<int>(b.size());
    x = Eigen::VectorXd::Zero(m).cwiseMax(lo).cwiseMin(hi);
    if (sweep(A, b, lo, hi, x, kGuessSweeps)) return;
    const double scale = b.cwiseAbs().maxCoeff() + 1e-300;
    std::vector<At> at(m);
    for (int i = 0; i < m; ++i) at[i] = x[i] <= lo[i] ? At::lo : x[i] >= hi[i] ? At::hi : At::free;
    std::vector<int> free;
    for (int pivot = 0; pivot < kPivots; ++pivot) {
        free.clear();
        Eigen::VectorXd fixed = Eigen::VectorXd::Zero(m);  // the rows at a bound, at it
        for (int i = 0; i < m; ++i) {
            if (lo[i] == hi[i]) at[i] = At::lo;
            if (at[i] == At::free)
                free.push_back(i);
            else
                fixed[i] = at[i] == At::lo ? lo[i] : hi[i];
        }
        const int nf = static_cast<int>(free.size());
        Eigen::MatrixXd Aff(nf, nf);
        Eigen::VectorXd rhs(nf);
        const Eigen::VectorXd pushed = b - A * fixed;
        for (int r = 0; r < nf; ++r) {
            rhs[r] = pushed[free[r]];
            for (int c = 0; c < nf; ++c) Aff(r, c) = A(free[r], free[c]);
        }
        const Eigen::VectorXd xf = Aff.llt().solve(rhs);
        Eigen::VectorXd next = fixed;
        for (int r = 0; r < nf; ++r) next[free[r]] = xf[r];
        // A free row out of its bounds goes to the bound it crossed; a bound row pushed the wrong way is
        // freed.
        bool changed = false;
        for (int r = 0; r < nf; ++r) {
            const int i = free[r];
            if (next[i] < lo[i])
                at[i] = At::lo, changed = true;
            else if (next[i] > hi[i])
                at[i] = At::hi, changed = true;
        }
        if (!changed) {
            const Eigen::VectorXd w = A * next - b;
            for (int i = 0; i < m; ++i) {
                if (lo[i] == hi[i]) continue;
                if ((at[i] == At::lo && w[i] < -kTolerance * scale) || (at[i] == At::hi && w[i] > kTolerance * scale))
                    at[i] = At::free, changed = true;
            }
        }
        if (!changed && next.allFinite()) {
            x = next;
            return;
        }
    }
    sweep(A, b, lo, hi, x, kSweeps);
}

}  // namespace neubot
