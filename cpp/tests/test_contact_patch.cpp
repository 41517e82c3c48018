// Thinning one module pair's contacts (contact_patch.hpp): the deepest point first, then the points that
// span the patch, the same choice on every call, and nothing dropped when there are few enough.
#include "neubot/contact_patch.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

using namespace neubot;

namespace {

dContact at(double x, double y, double depth) {
    dContact c;
    std::memset(&c, 0, sizeof c);
    c.geom.pos[0] = x;
    c.geom.pos[1] = y;
    c.geom.depth = depth;
    return c;
}

// A 3 x 3 grid of points on a 0.1 m patch, the centre the deepest.
std::vector<dContact> grid() {
    std::vector<dContact> g;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) g.push_back(at(0.05 * i, 0.05 * j, (i == 1 && j == 1) ? 0.01 : 0.001));
    return g;
}

}  // namespace

TEST(ContactPatch, FewEnoughAreAllKeptInTheirOrder) {
    std::vector<dContact> g = grid();
    EXPECT_EQ(spread_contacts(g, 9), 9);
    EXPECT_EQ(spread_contacts(g, 20), 9);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(g[k].geom.pos[0], grid()[k].geom.pos[0]);
}

TEST(ContactPatch, KeepsTheDeepestThenTheCorners) {
    std::vector<dContact> g = grid();
    ASSERT_EQ(spread_contacts(g, 5), 5);
    EXPECT_EQ(g[0].geom.depth, 0.01);  // the centre
    // From the centre every corner is the farthest; each next corner is the one farthest from those kept.
    int corners = 0;
    for (int k = 1; k < 5; ++k) {
        const bool x_edge = g[k].geom.pos[0] == 0.0 || g[k].geom.pos[0] == 0.1;
        const bool y_edge = g[k].geom.pos[1] == 0.0 || g[k].geom.pos[1] == 0.1;
        corners += x_edge && y_edge;
    }
    EXPECT_EQ(corners, 4);
}

TEST(ContactPatch, TheSameChoiceEveryTime) {
    std::vector<dContact> a = grid(), b = grid();
    spread_contacts(a, 3);
    spread_contacts(b, 3);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(a[k].geom.pos[0], b[k].geom.pos[0]);
        EXPECT_EQ(a[k].geom.pos[1], b[k].geom.pos[1]);
    }
    // Ties (equal depths, equal distances) go to the earlier point.
    std::vector<dContact> flat(4, at(0, 0, 0.001));
    flat[1] = at(1, 0, 0.001);
    flat[2] = at(-1, 0, 0.001);
    flat[3] = at(0.5, 0, 0.001);
    ASSERT_EQ(spread_contacts(flat, 2), 2);
    EXPECT_EQ(flat[0].geom.pos[0], 0.0);
    EXPECT_EQ(flat[1].geom.pos[0], 1.0);
}
