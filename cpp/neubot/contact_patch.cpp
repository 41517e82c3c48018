#include "neubot/contact_patch.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace neubot {
namespace {

double squared_distance(const dContact& a, const dContact& b) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = a.geom.pos[k] - b.geom.pos[k];
        s += d * d;
    }
    return s;
}

}  // namespace

int spread_contacts(std::vector<dContact>& contacts, int keep) {
    const int n = static_cast<int>(contacts.size());
    if (n <= keep) return n;
    int deepest = 0;
    for (int i = 1; i < n; ++i)
        if (contacts[i].geom.depth > contacts[deepest].geom.depth) deepest = i;
    std::swap(contacts[0], contacts[deepest]);
    // nearest[i]: squared distance from contact i to the nearest kept one (the kept are [0, k)).
    std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
    for (int k = 1; k < keep; ++k) {
        int far = k;
        for (int i = k; i < n; ++i) {
            nearest[i] = std::min(nearest[i], squared_distance(contacts[i], contacts[k - 1]));
            if (nearest[i] > nearest[far]) far = i;
        }
        std::swap(contacts[k], contacts[far]);
        std::swap(nearest[k], nearest[far]);
    }
    return keep;
}

}  // namespace neubot
