#include "neubot/box_lcp.hpp"

#include <stdexcept>

namespace neubot {

void BoxLcp::solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& lo, const Eigen::Ref<const Eigen::VectorXd>& hi,
                   Eigen::Ref<Eigen::VectorXd> x) {
    const Eigen::Index m = b.size();
    if (A.rows() != m || A.cols() != m || lo.size() != m || hi.size() != m || x.size() != m)
        throw std::invalid_argument("BoxLcp::solve: A must be m x m and b, lo, hi and x of size m");
    DenseLcpMatrix dense(A);
    solve_operator(dense, b, lo, hi, x);
}

}  // namespace neubot
