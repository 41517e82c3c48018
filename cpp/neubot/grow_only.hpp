// Scratch storage that only grows.
#pragma once

#include <cstddef>
#include <vector>

namespace neubot {

// v's data, with room for at least n elements. std::vector::resize zero-fills whatever it grows back
// after a shrink, and the tree step's LCPs change size from one step to the next: that memset was 2 % of the steps
// of an evolved robot (callgrind, 2026-12-24). The caller writes each element before it reads it.
template <class T>
T* grown(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
    return v.data();
}

}  // namespace neubot
