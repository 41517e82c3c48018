// The contacts' boxed LCP (box_lcp.hpp): the solution, checked by its conditions.
#include "neubot/box_lcp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace neubot;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// w = A x - b: 0 strictly within the bounds, >= 0 at lo, <= 0 at hi (to tol).
void expect_solved(const MatrixXd& A, const VectorXd& b, const VectorXd& lo, const VectorXd& hi, const VectorXd& x,
                   double tol) {
    const VectorXd w = A * x - b;
    for (int i = 0; i < x.size(); ++i) {
        ASSERT_GE(x[i], lo[i]) << i;
        ASSERT_LE(x[i], hi[i]) << i;
        if (lo[i] == hi[i]) continue;
        if (x[i] == lo[i])
            EXPECT_GE(w[i], -tol) << i;
        else if (x[i] == hi[i])
            EXPECT_LE(w[i], tol) << i;
        else
            EXPECT_NEAR(w[i], 0.0, tol) << i;
    }
}

// Whether `sweeps` sweeps of projected Gauss-Seidel from 0 (the solver's first guess) meet the
// conditions to 1e-9.
bool settled_by_sweeps(const MatrixXd& A, const VectorXd& b, const VectorXd& lo, const VectorXd& hi, int sweeps) {
    VectorXd x = VectorXd::Zero(b.size()).cwiseMax(lo).cwiseMin(hi);
    for (int k = 0; k < sweeps; ++k)
        for (int i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i] + (b[i] - A.col(i).dot(x)) / A(i, i), lo[i], hi[i]);
    const VectorXd w = A * x - b;
    for (int i = 0; i < x.size(); ++i) {
        const bool at_lo = x[i] == lo[i], at_hi = x[i] == hi[i];
        if ((at_lo && w[i] < -1e-9) || (at_hi && w[i] > 1e-9) || (!at_lo && !at_hi && std::abs(w[i]) > 1e-9))
            return false;
    }
    return true;
}

}  // namespace

TEST(BoxLcp, SmallCasesHaveTheirKnownSolutions) {
    const MatrixXd A = (MatrixXd(2, 2) << 2, 0, 0, 2).finished();
    VectorXd x(2);
    BoxLcp().solve(A, (VectorXd(2) << 2, 4).finished(), VectorXd::Constant(2, -kInf), VectorXd::Constant(2, kInf), x);
    EXPECT_NEAR(x[0], 1, 1e-12);  // within its bounds: A x = b
    EXPECT_NEAR(x[1], 2, 1e-12);
    BoxLcp().solve(A, (VectorXd(2) << -2, 4).finished(), VectorXd::Zero(2), VectorXd::Constant(2, 1.0), x);
    EXPECT_EQ(x[0], 0);  // pushed below its lower bound: held there
    EXPECT_EQ(x[1], 1);  // and above its upper one
    BoxLcp().solve(A, (VectorXd(2) << 2, 4).finished(), VectorXd::Constant(2, 0.5), VectorXd::Constant(2, 0.5), x);
    EXPECT_EQ(x[0], 0.5);  // lo == hi: fixed
    EXPECT_EQ(x[1], 0.5);
}

TEST(BoxLcp, CoupledContactLikeProblemsMeetTheirConditions) {
    // Contact-like: rows coupled through shared bodies, soft normal rows (CFM), normal and friction
    // rows, bounds of every kind; many of the rows end at a bound, which the sweeps alone settle slowly.
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    int hard = 0;
    for (int trial = 0; trial < 50; ++trial) {
        const int m = 3 + 3 * (trial % 12);
        MatrixXd J(m, 12);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < 12; ++j) J(i, j) = normal(rng);
        MatrixXd A = J * J.transpose() / 12.0;
        VectorXd b(m), lo(m), hi(m);
        for (int i = 0; i < m; ++i) {
            b[i] = normal(rng);
            const bool normal_row = i % 3 == 0;
            A(i, i) += normal_row ? 1.0 : 0.05;
            lo[i] = normal_row ? 0.0 : -0.3;
            hi[i] = normal_row ? kInf : 0.3;
        }
        VectorXd x(m);
        BoxLcp().solve(A, b, lo, hi, x);
        expect_solved(A, b, lo, hi, x, 1e-9);
        hard += !settled_by_sweeps(A, b, lo, hi, 10);
    }
    EXPECT_GT(hard, 25);  // most need more than the first guess: the exact solves ran
}

namespace {

// A = diag(s) + U U^T, read through the state V = U^T x, as the tree step's contacts give theirs.
struct LowRankMatrix {
    const VectorXd& s;
    const MatrixXd& U;
    VectorXd V;
    double diagonal(int i) const { return s[i] + U.row(i).squaredNorm(); }
    void start(const double* x) { V = U.transpose() * Eigen::Map<const VectorXd>(x, U.rows()); }
    double row(int i, const double* x) const { return s[i] * x[i] + U.row(i).dot(V); }
    void moved(int i, double delta) { V += delta * U.row(i).transpose(); }
    void product(const double* x, double* out) {
        start(x);
        for (int i = 0; i < U.rows(); ++i) out[i] = row(i, x);
    }
    void block(const int* rows, int n, double* out) const {
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r)
                out[c * n + r] = U.row(rows[r]).dot(U.row(rows[c])) + (r == c ? s[rows[r]] : 0.0);
    }
};

}  // namespace

TEST(BoxLcp, AnOperatorThatKeepsItsProductGivesTheDenseSolution) {
    // Many more rows than the rank, as two modules pressed together give: the solution through the
    // operator is the one of A written out, to rounding, and meets the conditions.
    std::mt19937 rng(11);
    std::normal_distribution<double> normal;
    int free = 0, at_bound = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const int m = 30 + 6 * trial, k = 12 + 6 * (trial % 4);
        MatrixXd U(m, k);
        for (int i = 0; i < m; ++i)
            for (int j = 0; j < k; ++j) U(i, j) = normal(rng) / std::sqrt(k);
        VectorXd s(m), b(m), lo(m), hi(m);
        for (int i = 0; i < m; ++i) {
            const bool normal_row = i % 3 == 0;
            s[i] = normal_row ? 1.0 : 0.05;
            b[i] = normal(rng);
            lo[i] = normal_row ? 0.0 : -0.3;
            hi[i] = normal_row ? kInf : 0.3;
        }
        const MatrixXd A = MatrixXd(s.asDiagonal()) + U * U.transpose();
        VectorXd dense(m), through(m);
        BoxLcp().solve(A, b, lo, hi, dense);
        LowRankMatrix op{s, U, VectorXd()};
        BoxLcp().solve_operator(op, b, lo, hi, through);
        expect_solved(A, b, lo, hi, through, 1e-9);
        EXPECT_LT((through - dense).cwiseAbs().maxCoeff(), 1e-10) << trial;
        for (int i = 0; i < m; ++i) (lo[i] < through[i] && through[i] < hi[i] ? free : at_bound) += 1;
    }
    EXPECT_GT(free, 200);  // both kinds of rows, in numbers: the exact solves had work to do
    EXPECT_GT(at_bound, 200);
}
