// Whether a node's neighbours stay joined without it (it is no articulation point), by searching
// from all of them at once instead of computing every articulation point of the graph: a node at a
// time from each search in turn, searches joined where they meet, until all have met (yes) or the
// nodes of some that met run out (no: the smaller part is all that was walked). Core's Lattice and
// the planner's grid both use it; graphs as in articulation_points.h (up to six neighbours a node).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace evmc::core {

class SplitSearch {
public:
    // `firstSearch`: where the searches' counter starts (tests start it just before it wraps).
    explicit SplitSearch(int nodes = 0, std::uint32_t firstSearch = 0) : searches_(firstSearch) { resize(nodes); }
    // Room for nodes 0..nodes-1 (the marks of earlier searches stay valid).
    void resize(int nodes)
    {
        seenAt_.resize(static_cast<std::size_t>(std::max(0, nodes)), 0);
        seenFrom_.resize(seenAt_.size(), 0);
    }

    // neighbour(u, k) for k = 0..5: the node next to u that way, or a negative number for none; no
    // node twice for one u (face neighbours).
    // 1: the neighbours of `node` are joined without it (also with fewer than two neighbours);
    // 0: they are not; -1: undecided after walking `most` nodes.
    template <class Neighbour> int joinedWithout(int node, Neighbour&& neighbour, int most)
    {
        if (++searches_ == 0) { // wrapped: the old marks must not read as this search's
            std::fill(seenAt_.begin(), seenAt_.end(), 0u);
            searches_ = 1;
        }
        int m = 0;
        std::array<int, 6> head{}, set{};
        for (int k = 0; k < 6; ++k)
            if (const int v = neighbour(node, k); v >= 0) {
                queues_[static_cast<std::size_t>(m)].assign(1, v);
                mark(v, m);
                set[static_cast<std::size_t>(m)] = m;
                ++m;
            }
        auto root = [&](int a) {
            while (set[static_cast<std::size_t>(a)] != a)
                a = set[static_cast<std::size_t>(a)] = set[static_cast<std::size_t>(set[static_cast<std::size_t>(a)])];
            return a;
        };
        auto empty = [&](int i) {
            return head[static_cast<std::size_t>(i)] == static_cast<int>(queues_[static_cast<std::size_t>(i)].size());
        };
        int parts = m, walked = 0;
        while (parts > 1)
            for (int i = 0; i < m && parts > 1; ++i) {
                if (empty(i)) {
                    bool out = true;
                    for (int j = 0; j < m && out; ++j) out = root(j) != root(i) || empty(j);
                    if (out) return 0;
                    continue;
                }
                if (++walked > most) return -1;
                auto& queue = queues_[static_cast<std::size_t>(i)];
                const int u = queue[static_cast<std::size_t>(head[static_cast<std::size_t>(i)]++)];
                for (int k = 0; k < 6; ++k) {
                    const int v = neighbour(u, k);
                    if (v < 0 || v == node) continue;
                    if (seenAt_[static_cast<std::size_t>(v)] == searches_) {
                        const int a = root(seenFrom_[static_cast<std::size_t>(v)]), b = root(i);
                        if (a != b) {
                            set[static_cast<std::size_t>(a)] = b;
                            --parts;
                        }
                        continue;
                    }
                    mark(v, i);
                    queue.push_back(v);
                }
            }
        return 1;
    }

private:
    void mark(int v, int from)
    {
        seenAt_[static_cast<std::size_t>(v)] = searches_;
        seenFrom_[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(from);
    }

    std::vector<std::uint32_t> seenAt_;
    std::vector<std::uint8_t> seenFrom_;
    std::array<std::vector<int>, 6> queues_;
    std::uint32_t searches_ = 0;
};

} // namespace evmc::core
