// The small boxed LCP of the tree step's contacts (tree_step.hpp): find x with lo <= x <= hi and
// w = A x - b, where w >= 0 at lo, w <= 0 at hi and w = 0 strictly between; for a symmetric positive
// definite A (contact rows with CFM) it is the minimum of x'Ax/2 - b'x in the box, which is unique.
//
// ODE's Dantzig solver pivots to it exactly. Here: projected Gauss-Seidel sweeps guess which rows sit at
// a bound, then exact solves of the free rows correct the guess (block principal pivoting) until the
// conditions hold to rounding; should that not settle, the sweeps run on to a tolerance instead.
#pragma once

#include <Eigen/Dense>

namespace neubot {

// x: the solution. lo may be -inf and hi +inf; rows with lo == hi stay at that value.
void solve_box_lcp(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                   const Eigen::VectorXd& hi, Eigen::VectorXd& x);

}  // namespace neubot
