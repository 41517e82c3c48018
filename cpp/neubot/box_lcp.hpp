// The small boxed LCP of the tree step's contacts (tree_step.hpp): find x with lo <= x <= hi and
// w = A x - b, where w >= 0 at lo, w <= 0 at hi and w = 0 strictly between; for a symmetric positive
// definite A (contact rows with CFM) it is the minimum of x'Ax/2 - b'x in the box, which is unique.
//
// ODE's Dantzig solver pivots to it exactly. Here: sweeps of projected Gauss-Seidel guess which rows sit
// at a bound, and an exact solve of the free rows, with the others at their bounds, corrects the guess;
// where it does not meet the conditions, its projection into the box (when that lowers the objective)
// seeds more sweeps, and so on (Gauss-Seidel with subspace minimisation). Should that not settle, the
// sweeps run on to a tolerance instead.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace neubot {

class BoxLcp {
public:
    // x (of b's size): the solution. lo may be -inf and hi +inf; rows with lo == hi stay at that value.
    void solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
               const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
               Eigen::Ref<Eigen::VectorXd> x);

private:
    // The solve's vectors and its matrix of free rows, in storage that only grows: a tree step solves two
    // LCPs an island, of other sizes each time, and Eigen's own vectors were freed and allocated anew for
    // each (2 % of an evolved robot's episode in malloc and free).
    std::vector<double> store_;
    std::vector<int> free_;
};

}  // namespace neubot
