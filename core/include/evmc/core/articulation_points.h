// Articulation points of a graph whose nodes have up to six neighbours (the face neighbours of a
// cell): the nodes whose removal splits their component. Iterative Tarjan, so deep shapes (a long
// line of cubes) do not overflow the stack. Core's Lattice and the planner's grid both use it.
#pragma once

#include <algorithm>
#include <vector>

namespace evmc::core {

// neighbour(u, k) for k = 0..5: the node next to u that way, or a negative number for none.
// art[u] becomes 1 for each articulation point, 0 otherwise (art gets n entries).
template <class Neighbour> void articulationPoints(int n, Neighbour&& neighbour, std::vector<char>& art)
{
    art.assign(static_cast<std::size_t>(n), 0);
    std::vector<int> disc(n, -1), low(n, 0), parent(n, -1), children(n, 0), next(n, 0), stack;
    int timer = 0;
    for (int root = 0; root < n; ++root) {
        if (disc[root] >= 0) continue;
        disc[root] = low[root] = timer++;
        stack.push_back(root);
        while (!stack.empty()) {
            const int u = stack.back();
            if (next[u] < 6) {
                const int v = neighbour(u, next[u]++);
                if (v < 0) continue;
                if (disc[v] < 0) {
                    parent[v] = u;
                    ++children[u];
                    disc[v] = low[v] = timer++;
                    stack.push_back(v);
                } else if (v != parent[u]) {
                    low[u] = std::min(low[u], disc[v]);
                }
            } else {
                stack.pop_back();
                const int p = parent[u];
                if (p >= 0) {
                    low[p] = std::min(low[p], low[u]);
                    if (parent[p] >= 0 && low[u] >= disc[p]) art[p] = 1;
                }
            }
        }
        if (children[root] > 1) art[root] = 1;
    }
}

// occ[i] for the 3x3x3 block around a cell (i = x + 3y + 9z, offsets -1..1, the cell itself 13):
// true when the occupied cells of the block, the centre left out, join all of the centre's face
// neighbours: a way round the cell exists, so removing it disconnects nothing. False says only
// that the block alone does not show it.
inline bool reconnectsLocally(const bool (&occ)[27])
{
    const int faceIdx[6] = {14, 12, 16, 10, 22, 4};
    int start = -1, targets = 0;
    for (int f : faceIdx)
        if (occ[f]) {
            if (start < 0) start = f;
            ++targets;
        }
    if (targets <= 1) return true;
    bool seen[27] = {};
    int stack[27], top = 0;
    stack[top++] = start;
    seen[start] = true;
    while (top) {
        const int i = stack[--top];
        const int x = i % 3, y = (i / 3) % 3, z = i / 9;
        const int nb[6][3] = {{x + 1, y, z}, {x - 1, y, z}, {x, y + 1, z}, {x, y - 1, z}, {x, y, z + 1}, {x, y, z - 1}};
        for (const auto& n : nb) {
            if (n[0] < 0 || n[0] > 2 || n[1] < 0 || n[1] > 2 || n[2] < 0 || n[2] > 2) continue;
            const int j = n[0] + n[1] * 3 + n[2] * 9;
            if (occ[j] && !seen[j] && j != 13) {
                seen[j] = true;
                stack[top++] = j;
            }
        }
    }
    for (int f : faceIdx)
        if (occ[f] && !seen[f]) return false;
    return true;
}

} // namespace evmc::core
