#include "neubot/box_lcp.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace neubot {
namespace {

constexpr int kGuessSweeps = 3;       // sweeps before the first exact solve (1, 2, 3, 10: 190, 167, 162, 235 M
                                      // instructions over four evolved robots' episodes, 2026-12-24)
constexpr int kPolishSweeps = 3;      // and before each of the others
constexpr int kPivots = 50;           // exact solves before giving up on them
constexpr int kSweeps = 5000;         // the fallback's sweeps at most
constexpr double kTolerance = 1e-13;  // relative, on w and on the sweeps' steps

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
    const double scale = b.cwiseAbs().maxCoeff() + 1e-300;
    auto energy = [&](const Eigen::VectorXd& v) { return 0.5 * v.dot(A * v) - b.dot(v); };
    x = Eigen::VectorXd::Zero(m).cwiseMax(lo).cwiseMin(hi);
    std::vector<int> free;
    for (int pivot = 0; pivot < kPivots; ++pivot) {
        // Sweeps guess which rows sit at a bound, and an exact solve of the others corrects the guess
        // (Gauss-Seidel with subspace minimisation): done when the solve meets the conditions.
        if (sweep(A, b, lo, hi, x, pivot == 0 ? kGuessSweeps : kPolishSweeps)) return;
        free.clear();
        Eigen::VectorXd fixed = Eigen::VectorXd::Zero(m);  // the rows at a bound, at it
        for (int i = 0; i < m; ++i) {
            if (lo[i] < x[i] && x[i] < hi[i])
                free.push_back(i);
            else
                fixed[i] = x[i] <= lo[i] ? lo[i] : hi[i];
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
        if (!next.allFinite()) break;
        // Solved if the free rows stay within their bounds and no row at a bound is pushed off it.
        bool solved = true;
        for (int r = 0; r < nf && solved; ++r) solved = lo[free[r]] <= next[free[r]] && next[free[r]] <= hi[free[r]];
        if (solved) {
            const Eigen::VectorXd w = A * next - b;
            for (int i = 0; i < m && solved; ++i) {
                if (lo[i] == hi[i] || (lo[i] < next[i] && next[i] < hi[i])) continue;
                solved = next[i] <= lo[i] ? w[i] >= -kTolerance * scale : w[i] <= kTolerance * scale;
            }
        }
        if (solved) {
            x = next;
            return;
        }
        // Otherwise the solve projected into the box, where that lowers the objective, seeds the next sweeps.
        const Eigen::VectorXd projected = next.cwiseMax(lo).cwiseMin(hi);
        if (energy(projected) < energy(x)) x = projected;
    }
    sweep(A, b, lo, hi, x, kSweeps);
}

}  // namespace neubot
