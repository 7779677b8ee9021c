// Disjoint sets over 0..n-1 with path halving; a set's root is its smallest member, so results
// (component ids, region order) do not depend on the order of the unions. Mesh diagnostics use
// it for components and holes, compare for its out-of-tolerance regions.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace voxray {

class UnionFind {
public:
    explicit UnionFind(size_t n) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), uint32_t(0)); }
    uint32_t find(uint32_t x) {
        while (m_parent[x] != x) {
            m_parent[x] = m_parent[m_parent[x]];
            x = m_parent[x];
        }
        return x;
    }
    void unite(uint32_t a, uint32_t b) {
        a = find(a), b = find(b);
        if (a != b) m_parent[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<uint32_t> m_parent;
};

}  // namespace voxray
