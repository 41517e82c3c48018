// The small boxed LCP of the tree step's contacts (tree_step.hpp): find x with lo <= x <= hi and
// w = A x - b, where w >= 0 at lo, w <= 0 at hi and w = 0 strictly between; for a symmetric positive
// definite A (contact rows with CFM) it is the minimum of x'Ax/2 - b'x in the box, which is unique.
//
// ODE's Dantzig solver pivots to it exactly. Here: sweeps of projected Gauss-Seidel guess which rows sit
// at a bound, and an exact solve of the free rows, with the others at their bounds, corrects the guess;
// where it does not meet the conditions, its projection into the box (when that lowers the objective)
// seeds more sweeps, and so on (Gauss-Seidel with subspace minimisation). Should that not settle, the
// sweeps run on to a tolerance instead.
//
// The solver reads A through an operator, so that A need not be written out: the contacts' A is
// S + J P J^T, of rank at most 6 a touched body plus a diagonal, and its rows are many more than that
// rank (2-7 bodies, up to 133 rows in 20 evolved robots of a run); its operator (tree_step.cpp) keeps
// the bodies' response P J^T x for the sweeps and writes out only the free rows' block. An operator has:
//     double diagonal(int i) const;                      // A_ii
//     void start(const double* x);                        // x is the vector whose rows row() gives
//     double row(int i, const double* x) const;           // (A x)_i, x as start() and the moves since left it
//     void moved(int i, double delta);                     // x_i moved by delta
//     void product(const double* x, double* out);         // out = A x (it may restart the state)
//     void block(const int* rows, int n, double* out) const;  // A of those rows, n x n, column-major
#pragma once

#include "neubot/grow_only.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace neubot {

// A written out: each row a dot product. A must outlive it.
class DenseLcpMatrix {
public:
    explicit DenseLcpMatrix(const Eigen::Ref<const Eigen::MatrixXd>& A)
        : A_(A.data(), A.rows(), A.cols(), Eigen::OuterStride<>(A.outerStride())) {}
    double diagonal(int i) const { return A_(i, i); }
    void start(const double*) {}
    double row(int i, const double* x) const {  // A is symmetric: its column, contiguous, is its row
        return A_.col(i).dot(Eigen::Map<const Eigen::VectorXd>(x, A_.rows()));
    }
    void moved(int, double) {}
    void product(const double* x, double* out) {
        Eigen::Map<Eigen::VectorXd>(out, A_.rows()).noalias() = A_ * Eigen::Map<const Eigen::VectorXd>(x, A_.rows());
    }
    void block(const int* rows, int n, double* out) const {
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) out[c * n + r] = A_(rows[r], rows[c]);
    }

private:
    Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> A_;
};

class BoxLcp {
public:
    // x (of b's size): the solution. lo may be -inf and hi +inf; rows with lo == hi stay at that value.
    // Throws std::invalid_argument where the sizes disagree.
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
               const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
               Eigen::Ref<Eigen::VectorXd> x);
    // The same for A given by an operator (above) of b's size.
    template <class Op>
    void solve_operator(Op& A, const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& lo,
                        const Eigen::Ref<const Eigen::VectorXd>& hi, Eigen::Ref<Eigen::VectorXd> x);

private:
    // Sweeps before the first exact solve. Steps of 20 children of a run's generation 151 and of four
    // evolved robots, in G instructions (2026-12-24), through the contacts' operator: 3: 7.62 and 1.512,
    // 4: 7.51 and 1.517, 6: 7.49 and 1.539, 10: 7.56 and 1.569.
    static constexpr int kGuessSweeps = 4;
    static constexpr int kPolishSweeps = 3;      // and before each of the others
    static constexpr int kPivots = 50;           // exact solves before giving up on them
    static constexpr int kSweeps = 5000;         // the fallback's sweeps at most
    static constexpr double kTolerance = 1e-13;  // relative, on w and on the sweeps' steps
    static constexpr int kRestart = 16;          // sweeps between restarts of the operator's state

    // Sweeps of projected Gauss-Seidel from x; returns whether a sweep moved nothing by more than the
    // tolerance.
    template <class Op>
    static bool sweep(Op& A, const double* diagonal, const Eigen::Ref<const Eigen::VectorXd>& b,
                      const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
                      Eigen::Ref<Eigen::VectorXd> x, int sweeps);

    // The solve's vectors and its matrix of free rows, in storage that only grows: a tree step solves two
    // LCPs an island, of other sizes each time, and Eigen's own vectors were freed and allocated anew for
    // each (2 % of an evolved robot's episode in malloc and free).
    std::vector<double> store_;
    std::vector<int> free_;
};

template <class Op>
bool BoxLcp::sweep(Op& A, const double* diagonal, const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
                   Eigen::Ref<Eigen::VectorXd> x, int sweeps) {
    for (int k = 0; k < sweeps; ++k) {
        // The operator's state anew now and then: moves add up their rounding over the fallback's sweeps.
        if (k % kRestart == 0) A.start(x.data());
        double moved = 0, largest = 0;
        for (int i = 0; i < x.size(); ++i) {
            const double next = std::clamp(x[i] + (b[i] - A.row(i, x.data())) / diagonal[i], lo[i], hi[i]);
            if (next != x[i]) A.moved(i, next - x[i]);
            moved = std::max(moved, std::abs(next - x[i]));
            largest = std::max(largest, std::abs(next));
            x[i] = next;
        }
        if (moved <= kTolerance * largest) return true;
    }
    return false;
}

template <class Op>
void BoxLcp::solve_operator(Op& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                            const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
                            Eigen::Ref<Eigen::VectorXd> x) {
    using Vector = Eigen::Map<Eigen::VectorXd>;
    const Eigen::Index m = b.size();
    double* at = grown(store_, static_cast<std::size_t>(m) * (m + 7));
    Vector fixed(at, m), pushed(at + m, m), next(at + 2 * m, m), w(at + 3 * m, m), projected(at + 4 * m, m);
    double* rhs_at = at + 5 * m;
    double* diagonal = at + 6 * m;
    double* free_at = at + 7 * m;  // the free rows' block of A, nf x nf
    for (int i = 0; i < m; ++i) diagonal[i] = A.diagonal(i);
    const double scale = b.cwiseAbs().maxCoeff() + 1e-300;
    auto energy = [&](const Eigen::Ref<const Eigen::VectorXd>& v) {  // w as scratch for A v
        A.product(v.data(), w.data());
        return 0.5 * v.dot(w) - b.dot(v);
    };
    x = Eigen::VectorXd::Zero(m).cwiseMax(lo).cwiseMin(hi);
    for (int pivot = 0; pivot < kPivots; ++pivot) {
        // Sweeps guess which rows sit at a bound, and an exact solve of the others corrects the guess
        // (Gauss-Seidel with subspace minimisation): done when the solve meets the conditions.
        if (sweep(A, diagonal, b, lo, hi, x, pivot == 0 ? kGuessSweeps : kPolishSweeps)) return;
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
        A.product(fixed.data(), w.data());  // w as scratch: b - A fixed, as the product then the difference
        pushed = b - w;
        for (int r = 0; r < nf; ++r) rhs[r] = pushed[free_[r]];
        A.block(free_.data(), nf, free_at);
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
            A.product(next.data(), w.data());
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
    sweep(A, diagonal, b, lo, hi, x, kSweeps);
}

}  // namespace neubot
