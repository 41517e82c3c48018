// The tree step's block inverse (definite_inverse.hpp), against Eigen's LU inverse.
#include "neubot/definite_inverse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace neubot;
using Mat6 = Eigen::Matrix<double, 6, 6>;

namespace {

Mat6 random_spd(std::mt19937_64& rng, double spread) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Mat6 B;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) B(i, j) = u(rng);
    Mat6 D = Mat6::Zero();
    for (int i = 0; i < 6; ++i) D(i, i) = std::pow(spread, i / 5.0);  // condition number about spread
    return B * D * B.transpose() + 1e-3 * Mat6::Identity();
}

}  // namespace

TEST(DefiniteInverse, InvertsPositiveAndNegativeDefiniteBlocks) {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const Mat6 A = random_spd(rng, trial % 2 ? 1e4 : 10.0);
        for (double sign : {1.0, -1.0}) {
            const Mat6 S = sign * A;
            Mat6 M;
            ASSERT_TRUE(definite_inverse(S, sign, M)) << trial;
            EXPECT_EQ(M, M.transpose());  // exactly symmetric
            const double scale = S.inverse().norm();
            EXPECT_LT((M - S.inverse()).norm(), 1e-9 * scale) << trial;
            EXPECT_LT((S * M - Mat6::Identity()).norm(), 1e-8) << trial;
        }
    }
}

TEST(DefiniteInverse, RefusesAMatrixThatIsNotDefiniteOfTheSign) {
    Mat6 A = Mat6::Identity();
    Mat6 M;
    EXPECT_FALSE(definite_inverse(A, -1.0, M));  // positive, asked as negative
    EXPECT_FALSE(definite_inverse(-A, 1.0, M));
    A(3, 3) = -1.0;  // indefinite
    EXPECT_FALSE(definite_inverse(A, 1.0, M));
    EXPECT_FALSE(definite_inverse(A, -1.0, M));
    A(3, 3) = 0.0;  // singular
    EXPECT_FALSE(definite_inverse(A, 1.0, M));
    // a Schur complement that rounding leaves at 0: [[1, 1], [1, 1]] in a corner
    Mat6 B = Mat6::Identity();
    B(0, 1) = B(1, 0) = 1.0;
    EXPECT_FALSE(definite_inverse(B, 1.0, M));
}
