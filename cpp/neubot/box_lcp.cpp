#include "neubot/box_lcp.hpp"

#include "neubot/grow_only.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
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
bool sweep(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
           const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
           Eigen::Ref<Eigen::VectorXd> x, int sweeps) {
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

void BoxLcp::solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
                   Eigen::Ref<Eigen::VectorXd> x) {
    using Vector = Eigen::Map<Eigen::VectorXd>;
    const Eigen::Index m = b.size();
    if (A.rows() != m || A.cols() != m || lo.size() != m || hi.size() != m || x.size() != m)
        throw std::invalid_argument("BoxLcp::solve: A must be m x m and b, lo, hi and x of size m");
    double* at = grown(store_, static_cast<std::size_t>(m) * (m + 6));
    Vector fixed(at, m), pushed(at + m, m), next(at + 2 * m, m), w(at + 3 * m, m), projected(at + 4 * m, m);
    double* rhs_at = at + 5 * m;
    double* free_at = at + 6 * m;  // the free rows' block of A, nf x nf
    const double scale = b.cwiseAbs().maxCoeff() + 1e-300;
    auto energy = [&](const Eigen::Ref<const Eigen::VectorXd>& v) {  // w as scratch for A v
        w.noalias() = A * v;
        return 0.5 * v.dot(w) - b.dot(v);
    };
    x = Eigen::VectorXd::Zero(m).cwiseMax(lo).cwiseMin(hi);
    for (int pivot = 0; pivot < kPivots; ++pivot) {
        // Sweeps guess which rows sit at a bound, and an exact solve of the others corrects the guess
        // (Gauss-Seidel with subspace minimisation): done when the solve meets the conditions.
        if (sweep(A, b, lo, hi, x, pivot == 0 ? kGuessSweeps : kPolishSweeps)) return;
        free_.clear();
        fixed.setZero();  // the rows at a bound, at it
        for (int i = 0; i < m; ++i) {
            if (lo[i] < x[i] && x[i] < hi[i])
                free_.push_back(i);
            else
                fixed[i] = x[i] <= lo[i] ? lo[i] : hi[i];
        }
        const int nf = static_cast<int>(free_.size());
        Eigen::Map<Eigen::MatrixXd> Aff(free_at, nf, nf);
        Vector rhs(rhs_at, nf);
        w.noalias() = A * fixed;  // w as scratch: b - A fixed, as the product then the difference
        pushed = b - w;
        for (int r = 0; r < nf; ++r) {
            rhs[r] = pushed[free_[r]];
            for (int c = 0; c < nf; ++c) Aff(r, c) = A(free_[r], free_[c]);
        }
        Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Aff);  // in place, in Aff
        llt.solveInPlace(rhs);
        next = fixed;
        for (int r = 0; r < nf; ++r) next[free_[r]] = rhs[r];
        if (!next.allFinite()) break;
        // Solved if the free rows stay within their bounds and no row at a bound is pushed off it.
        bool solved = true;
        for (int r = 0; r < nf && solved; ++r)
            solved = lo[free_[r]] <= next[free_[r]] && next[free_[r]] <= hi[free_[r]];
        if (solved) {
            w.noalias() = A * next;
            w -= b;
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
        projected = next.cwiseMax(lo).cwiseMin(hi);
        if (energy(projected) < energy(x)) x = projected;
    }
    sweep(A, b, lo, hi, x, kSweeps);
}

}  // namespace neubot
