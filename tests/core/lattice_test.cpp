#include "reference_model.h"

#include "evmc/core/cell_map.h"
#include "evmc/core/lattice.h"
#include "evmc/core/split_search.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace evmc::core;

TEST(CellMap, AgreesWithStdMapUnderRandomInsertAndErase)
{
    std::mt19937 rng(1);
    CellMap m;
    std::map<Vec3i, int> ref;
    std::uniform_int_distribution<int> coord(-6, 6);
    for (int n = 0; n < 200000; ++n) {
        const Vec3i c{coord(rng), coord(rng), coord(rng)};
        if (rng() % 3 == 0) {
            m.erase(c);
            ref.erase(c);
        } else {
            const int v = static_cast<int>(rng() % 1000);
            m.set(c, v);
            ref[c] = v;
        }
        if (n % 1000 == 0) {
            ASSERT_EQ(m.size(), ref.size());
            for (int x = -6; x <= 6; ++x)
                for (int y = -6; y <= 6; ++y)
                    for (int z = -6; z <= 6; ++z) {
                        auto it = ref.find({x, y, z});
                        ASSERT_EQ(m.find({x, y, z}), it == ref.end() ? CellMap::kNone : it->second);
                    }
        }
    }
}

TEST(CellMap, FarCoordinatesDoNotCollide)
{
    CellMap m;
    m.set({kMaxCoordinate, -kMaxCoordinate, 0}, 1);
    m.set({-kMaxCoordinate, kMaxCoordinate, 0}, 2);
    m.set({0, 0, 0}, 3);
    EXPECT_EQ(m.find({kMaxCoordinate, -kMaxCoordinate, 0}), 1);
    EXPECT_EQ(m.find({-kMaxCoordinate, kMaxCoordinate, 0}), 2);
    EXPECT_EQ(m.find({0, 0, 0}), 3);
    EXPECT_EQ(m.find({1, 0, 0}), CellMap::kNone);
}

TEST(Lattice, AddRejectsBadCubes)
{
    Lattice l;
    EXPECT_EQ(l.add({1, {0, 0, 0}, {}, 0}), Lattice::AddError::None);
    EXPECT_EQ(l.add({1, {1, 0, 0}, {}, 0}), Lattice::AddError::DuplicateId);
    EXPECT_EQ(l.add({2, {0, 0, 0}, {}, 0}), Lattice::AddError::CellTaken);
    EXPECT_EQ(l.add({0, {2, 0, 0}, {}, 0}), Lattice::AddError::BadId);
    EXPECT_EQ(l.add({3, {kMaxCoordinate + 1, 0, 0}, {}, 0}), Lattice::AddError::CellOutOfRange);
    EXPECT_EQ(l.size(), 1u);
}

TEST(Lattice, RemoveAndPlaceKeepIndexesConsistent)
{
    Lattice l;
    for (int k = 1; k <= 10; ++k) l.add({k, {k, 0, 0}, {}, 0});
    EXPECT_TRUE(l.remove(3));
    EXPECT_FALSE(l.remove(3));
    EXPECT_EQ(l.find(3), nullptr);
    EXPECT_EQ(l.idAt({3, 0, 0}), 0);
    EXPECT_EQ(l.find(10)->cell, (Vec3i{10, 0, 0}));
    EXPECT_EQ(l.idAt({10, 0, 0}), 10);
    EXPECT_FALSE(l.place(4, {5, 0, 0}, {})); // occupied
    EXPECT_TRUE(l.place(4, {3, 0, 0}, Orientation::quarterTurn(Axis::Z, 1)));
    EXPECT_EQ(l.idAt({3, 0, 0}), 4);
    EXPECT_EQ(l.idAt({4, 0, 0}), 0);
    EXPECT_EQ(l.nextFreeId(), 11);
}

TEST(Lattice, ArticulationAgreesWithBruteForce)
{
    std::mt19937 rng(99);
    for (int shape = 0; shape < 200; ++shape) {
        Lattice l;
        l.add({1, {0, 0, 0}, {}, 0});
        const int n = 2 + static_cast<int>(rng() % 60);
        const bool flat = shape % 2 == 0; // half of them in a plane: many bridges
        while (static_cast<int>(l.size()) < n) {
            const Cube& from = l.cubes()[rng() % l.size()];
            Vec3i cell = from.cell + kFaceDirections[rng() % (flat ? 4 : 6)];
            if (!l.occupied(cell)) l.add({static_cast<int>(l.size()) + 1, cell, {}, 0});
        }
        ASSERT_TRUE(l.isConnected());
        for (const Cube& c : l.cubes())
            ASSERT_EQ(l.staysConnectedWithout(c.id), evmc::test::connectedWithout(l, c.id))
                << "shape " << shape << " cube " << c.id;
    }
}

// One question per configuration, as in a replay: each is answered by the search from the cube's
// neighbours (or, past its quarter of the cubes, by the articulation points), never from a cache.
TEST(Lattice, StaysConnectedWithoutAgreesWithBruteForceOneQuestionPerConfiguration)
{
    std::mt19937 rng(7);
    std::vector<Lattice> shapes;
    for (int shape = 0; shape < 60; ++shape) {
        Lattice l;
        l.add({1, {0, 0, 0}, {}, 0});
        const int n = 2 + static_cast<int>(rng() % 300);
        const bool flat = shape % 2 == 0;
        while (static_cast<int>(l.size()) < n) {
            const Cube& from = l.cubes()[rng() % l.size()];
            const Vec3i cell = from.cell + kFaceDirections[rng() % (flat ? 4 : 6)];
            if (!l.occupied(cell)) l.add({static_cast<int>(l.size()) + 1, cell, {}, 0});
        }
        shapes.push_back(l);
    }
    // A ring, where no cube splits it and no block round a cube shows a way round it, and a line,
    // where every cube inside splits it: both walk past the search's limit in the middle.
    Lattice ring, line;
    for (int i = 0; i < 400; ++i) {
        const Vec3i c = i < 100   ? Vec3i{i, 0, 0}
                        : i < 200 ? Vec3i{100, i - 100, 0}
                        : i < 300 ? Vec3i{300 - i, 100, 0}
                                  : Vec3i{0, 400 - i, 0};
        ring.add({i + 1, c, {}, 0});
        line.add({i + 1, {i, 0, 0}, {}, 0});
    }
    shapes.push_back(ring);
    shapes.push_back(line);
    int cuts = 0, others = 0;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        ASSERT_TRUE(shapes[s].isConnected());
        for (const Cube& c : shapes[s].cubes()) {
            const Lattice fresh = shapes[s]; // a copy keeps no search of the original
            const bool expected = evmc::test::connectedWithout(fresh, c.id);
            ASSERT_EQ(fresh.staysConnectedWithout(c.id), expected) << "shape " << s << " cube " << c.id;
            (expected ? others : cuts) += 1;
        }
    }
    EXPECT_GT(cuts, 1000);
    EXPECT_GT(others, 1000);
}

// Many questions in one configuration: after a few searches the articulation points answer, the
// same way.
TEST(Lattice, StaysConnectedWithoutAnswersTheSameAfterItsSearchesAndAfterAChange)
{
    Lattice line;
    for (int i = 0; i < 50; ++i) line.add({i + 1, {i, 0, 0}, {}, 0});
    for (int round = 0; round < 2; ++round) {
        for (const Cube& c : line.cubes())
            EXPECT_EQ(line.staysConnectedWithout(c.id), c.id == 1 || c.id == 50) << "cube " << c.id;
        // Closing the line into a U joins its ends' neighbours a way round: no cube of the bottom
        // row splits it any more.
        if (round == 0) {
            int id = 51;
            for (int y = 1; y <= 3; ++y) line.add({id++, {49, y, 0}, {}, 0});
            for (int x = 48; x >= 0; --x) line.add({id++, {x, 3, 0}, {}, 0});
            for (int y = 2; y >= 1; --y) line.add({id++, {0, y, 0}, {}, 0});
            for (const Cube& c : line.cubes()) EXPECT_TRUE(line.staysConnectedWithout(c.id)) << "cube " << c.id;
            line = Lattice{};
            for (int i = 0; i < 50; ++i) line.add({i + 1, {i, 0, 0}, {}, 0});
        }
    }
}

namespace {
// Whether removing cube `id` leaves no more pieces than there were (an isolated cube: one fewer).
bool splitsNothing(const Lattice& l, int id)
{
    Lattice without = l;
    without.remove(id);
    return without.components().size() <= l.components().size();
}
} // namespace

// One lattice changed at random (cubes added, removed, moved, often into several pieces), a few
// questions after each change: the searches' marks of earlier configurations, the cube indexes
// that remove() swaps and the questions past the searches all answer as the pieces do.
TEST(Lattice, StaysConnectedWithoutAgreesWithThePiecesThroughChanges)
{
    std::mt19937 rng(11);
    Lattice l;
    int nextId = 1;
    auto randomCell = [&] {
        return Vec3i{static_cast<int>(rng() % 7), static_cast<int>(rng() % 7), static_cast<int>(rng() % 3)};
    };
    int questions = 0, cuts = 0;
    for (int change = 0; change < 3000; ++change) {
        const auto what = rng() % 3;
        const Vec3i cell = randomCell();
        if ((what == 0 || l.size() < 20) && l.size() < 100) {
            if (!l.occupied(cell)) l.add({nextId++, cell, {}, 0});
        } else if (what == 1) {
            l.remove(l.cubes()[rng() % l.size()].id);
        } else if (!l.occupied(cell)) {
            const Cube c = l.cubes()[rng() % l.size()];
            l.place(c.id, cell, c.orientation);
        }
        if (l.empty()) continue;
        for (auto q = 1 + rng() % 6; q > 0; --q) {
            const int id = l.cubes()[rng() % l.size()].id;
            const bool expected = splitsNothing(l, id);
            ASSERT_EQ(l.staysConnectedWithout(id), expected) << "change " << change << " cube " << id;
            ++questions;
            cuts += !expected;
        }
    }
    EXPECT_GT(cuts, 500);
    EXPECT_GT(questions, 8000);
}

// The search on its own, one object for many graphs (cells of a box, random ones filled), its
// counter wrapping round on the way, against the pieces counted by a plain search.
TEST(SplitSearch, AnswersAsThePiecesDoAcrossTheCountersWrap)
{
    constexpr int kX = 8, kY = 8, kZ = 3, kN = kX * kY * kZ;
    std::mt19937 rng(5);
    SplitSearch search(kN, 0xffffffffu - 300);
    std::vector<char> filled(kN);
    auto neighbour = [&](int u, int k) {
        int x = u % kX, y = u / kX % kY, z = u / (kX * kY);
        (k / 2 == 0 ? x : k / 2 == 1 ? y : z) += k % 2 ? -1 : 1;
        if (x < 0 || y < 0 || z < 0 || x >= kX || y >= kY || z >= kZ) return -1;
        const int v = x + kX * (y + kY * z);
        return filled[static_cast<std::size_t>(v)] ? v : -1;
    };
    auto pieces = [&](int skip) {
        std::vector<char> seen(kN, 0);
        int count = 0;
        for (int s = 0; s < kN; ++s) {
            if (!filled[static_cast<std::size_t>(s)] || s == skip || seen[static_cast<std::size_t>(s)]) continue;
            ++count;
            std::vector<int> todo{s};
            seen[static_cast<std::size_t>(s)] = 1;
            while (!todo.empty()) {
                const int u = todo.back();
                todo.pop_back();
                for (int k = 0; k < 6; ++k)
                    if (const int v = neighbour(u, k); v >= 0 && v != skip && !seen[static_cast<std::size_t>(v)]) {
                        seen[static_cast<std::size_t>(v)] = 1;
                        todo.push_back(v);
                    }
            }
        }
        return count;
    };
    int asked = 0;
    for (int graph = 0; graph < 40; ++graph) {
        const auto density = 30 + rng() % 60;
        for (char& f : filled) f = rng() % 100 < density;
        const int all = pieces(-1);
        for (int u = 0; u < kN; ++u) {
            if (!filled[static_cast<std::size_t>(u)]) continue;
            int isolated = 1;
            for (int k = 0; k < 6; ++k) isolated &= neighbour(u, k) < 0;
            const int expected = pieces(u) <= all - isolated ? 1 : 0;
            ASSERT_EQ(search.joinedWithout(u, neighbour, kN), expected) << "graph " << graph << " node " << u;
            ++asked;
        }
    }
    EXPECT_GT(asked, 300); // past the wrap
}

TEST(Lattice, ComponentsLargestFirst)
{
    Lattice l;
    l.add({1, {0, 0, 0}, {}, 0});
    l.add({2, {5, 0, 0}, {}, 0});
    l.add({3, {6, 0, 0}, {}, 0});
    const auto comps = l.components();
    ASSERT_EQ(comps.size(), 2u);
    EXPECT_EQ(comps[0], (std::vector<int>{2, 3}));
    EXPECT_EQ(comps[1], (std::vector<int>{1}));
    EXPECT_FALSE(l.isConnected());
}
