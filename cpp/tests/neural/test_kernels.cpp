// The dense product serves every network up to 16 neurons and every one a tenth full (a co-evolved
// robot's coupled CPG): it must give the bits of the compressed rows it replaces, so that where a network
// falls of that line changes its speed, never its trajectory.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "neubot/neural/kernels.hpp"

namespace {

// What LeakyNetwork's compressed rows compute: each row's non-zero sources in order, multiply then add.
std::vector<double> by_rows(const std::vector<double>& m, const std::vector<double>& x, const std::vector<double>& w,
                            const std::vector<double>& input, const std::vector<double>& inv_tau, int n) {
    std::vector<double> dm(n);
    for (int i = 0; i < n; ++i) {
        double sum = input[i] - m[i];
        for (int j = 0; j < n; ++j) {
            const double wij = w[std::size_t(j) * n + i];
            if (wij != 0.0) sum += wij * x[j];
        }
        dm[i] = sum * inv_tau[i];
    }
    return dm;
}

}  // namespace

TEST(DenseDerivative, AddsEachRowsSourcesInOrderAsTheCompressedRowsDo) {
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    // 8 has its own kernel (split sums, not bit-equal); the rest cover blocks of 32, 16 and 4 rows and tails.
    for (int n : {1, 3, 5, 12, 16, 24, 32, 37, 40, 64, 70}) {
        std::vector<double> m(n), x(n), input(n), inv_tau(n), w(std::size_t(n) * n, 0.0), dm(n);
        for (int i = 0; i < n; ++i)
            m[i] = u(gen), x[i] = 0.5 + 0.25 * u(gen), input[i] = u(gen), inv_tau[i] = 10 + u(gen);
        for (double& v : w)
            if (u(gen) > 1.2) v = u(gen);  // a fifth of the weights, the density of an evolved CPG
        std::vector<int> sources;          // every third neuron feeds none, as a CPG's motoneurons
        for (int j = 0; j < n; ++j) {
            bool feeds = false;
            for (int i = 0; i < n; ++i) {
                double& wij = w[std::size_t(j) * n + i];
                if (j % 3 == 2) wij = 0.0;
                feeds = feeds || wij != 0.0;
            }
            if (feeds) sources.push_back(j);
        }
        std::vector<int> every(n);  // reading the columns of zeros too changes nothing
        for (int j = 0; j < n; ++j) every[j] = j;
        const std::vector<double> expected = by_rows(m, x, w, input, inv_tau, n);
        for (const std::vector<int>* read : {&sources, &every}) {
            neubot::detail::dense_derivative(m.data(), x.data(), w.data(), read->data(), int(read->size()),
                                             input.data(), inv_tau.data(), dm.data(), n);
            for (int i = 0; i < n; ++i)
                EXPECT_EQ(dm[i], expected[i]) << "n " << n << ", row " << i << ", " << read->size() << " sources";
        }
    }
}

TEST(SlicedDerivative, GivesTheCompressedRowsBitsWhateverTheRowLengths) {
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int n : {1, 4, 7, 17, 40, 113}) {
        for (double density : {0.02, 0.06, 0.3}) {
            std::vector<double> m(n), x(n), input(n), inv_tau(n), w(std::size_t(n) * n, 0.0), dm(n);
            for (int i = 0; i < n; ++i)
                m[i] = u(gen), x[i] = 0.5 + 0.25 * u(gen), input[i] = u(gen), inv_tau[i] = 10 + u(gen);
            std::vector<int> row_start{0}, col;
            std::vector<double> val;
            for (int i = 0; i < n; ++i) {  // rows by target, sources in order, as LeakyNetwork::build makes them
                for (int j = 0; j < n; ++j)
                    if ((u(gen) + 2.0) / 4.0 < density) {
                        w[std::size_t(j) * n + i] = u(gen);
                        col.push_back(j), val.push_back(w[std::size_t(j) * n + i]);
                    }
                row_start.push_back(int(col.size()));
            }
            const auto sliced = neubot::detail::SlicedRows::from_rows(row_start, col, val, n);
            neubot::detail::sliced_derivative(m.data(), x.data(), sliced, input.data(), inv_tau.data(), dm.data(), n);
            const std::vector<double> expected = by_rows(m, x, w, input, inv_tau, n);
            for (int i = 0; i < n; ++i)
                EXPECT_EQ(dm[i], expected[i]) << "n " << n << ", density " << density << ", row " << i;
        }
    }
}
