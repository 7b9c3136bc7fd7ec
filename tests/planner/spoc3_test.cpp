// SpOC-3: the exported decision vector replayed by an independent resolver written from SpOC-3's
// own resolution order (benchmarks/spoc3/README.md), not by core, and the score from an
// independent scorer reading the CSVs itself.
#include "plan_check.h"

#include "evmc/planner/spoc3.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace evmc::core {
namespace {

const std::string kSpoc3Dir = "/work/shared/benchmarks/spoc3";

struct Cell {
    int x = 0, y = 0, z = 0;
    auto operator<=>(const Cell&) const = default;
    Cell operator+(const Cell& o) const { return {x + o.x, y + o.y, z + o.z}; }
    Cell operator-(const Cell& o) const { return {x - o.x, y - o.y, z - o.z}; }
    Cell operator*(int k) const { return {x * k, y * k, z * k}; }
};

struct Csv {
    std::vector<Cell> cells;
    std::vector<int> types;
};

Csv readCsv(const std::string& path)
{
    Csv out;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::stringstream ss(line);
        std::array<int, 5> v{};
        char comma;
        ss >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4];
        out.cells.push_back({v[1], v[2], v[3]});
        out.types.push_back(v[4]);
    }
    return out;
}

// SpOC-3's way: commands in a plane's own 2D frame, candidates in its fixed order.
class Spoc3Resolver {
public:
    explicit Spoc3Resolver(std::vector<Cell> cells) : pos_(std::move(cells))
    {
        for (std::size_t i = 0; i < pos_.size(); ++i) at_[pos_[i]] = static_cast<int>(i);
    }
    const std::vector<Cell>& positions() const { return pos_; }

    // True when the command moved the cube.
    bool apply(int cube, int command)
    {
        // Plane frames: right, up.
        static const Cell frames[3][2] = {{{1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}};
        const Cell right = frames[command / 2][0], up = frames[command / 2][1];
        const bool ccw = command % 2 == 0;
        auto vec = [&](int r, int u) { return right * r + up * u; };
        struct Dir {
            int r, u;
        };
        const Dir Up{0, 1}, Left{-1, 0}, Down{0, -1}, Right{1, 0};
        auto motion = [&](Dir i) { return ccw ? Dir{i.u, -i.r} : Dir{-i.u, i.r}; };
        const Cell c = pos_[cube];
        if (!staysConnected(cube)) return false;
        const Dir order90[4] = {Up, Left, Down, Right};
        for (Dir d : order90) {
            const Cell i = vec(d.r, d.u), j = vec(motion(d).r, motion(d).u);
            if (full(c + i) && full(c + i + j) && !full(c + j) && !full(c - i) && !full(c - i + j))
                return move(cube, c + j);
        }
        const Dir ccw180[4] = {Down, Up, Left, Right}, cw180[4] = {Right, Left, Down, Up};
        for (Dir d : (ccw ? ccw180 : cw180)) {
            const Cell i = vec(d.r, d.u), j = vec(motion(d).r, motion(d).u);
            if (full(c + i) && !full(c + i + j) && !full(c + j) && !full(c + j * 2) && !full(c + i + j * 2) &&
                !full(c - i) && !full(c - i + j))
                return move(cube, c + i + j);
        }
        return false;
    }

private:
    bool full(const Cell& c) const { return at_.count(c) != 0; }
    bool move(int cube, const Cell& to)
    {
        at_.erase(pos_[cube]);
        pos_[cube] = to;
        at_[to] = cube;
        return true;
    }
    bool staysConnected(int cube) const
    {
        static const Cell faces[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        std::vector<Cell> nbrs;
        for (const Cell& f : faces)
            if (full(pos_[cube] + f)) nbrs.push_back(pos_[cube] + f);
        if (nbrs.size() <= 1) return true;
        std::set<Cell> seen{pos_[cube], nbrs[0]};
        std::vector<Cell> stack{nbrs[0]};
        while (!stack.empty()) {
            const Cell c = stack.back();
            stack.pop_back();
            for (const Cell& f : faces)
                if (full(c + f) && seen.insert(c + f).second) stack.push_back(c + f);
        }
        for (const Cell& n : nbrs)
            if (!seen.count(n)) return false;
        return true;
    }
    std::vector<Cell> pos_;
    std::map<Cell, int> at_;
};

int placedCubes(const std::vector<Cell>& cells, const std::vector<int>& types, const Csv& target)
{
    std::map<Cell, int> want;
    for (std::size_t k = 0; k < target.cells.size(); ++k) want[target.cells[k]] = target.types[k];
    int n = 0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        auto it = want.find(cells[k]);
        n += it != want.end() && it->second == types[k];
    }
    return n;
}

TEST(Spoc3, CommandNamesFollowEachPlanesOwnFrame)
{
    EXPECT_EQ(spoc3Command(Axis::Z, Direction::CCW), 0);
    EXPECT_EQ(spoc3Command(Axis::Z, Direction::CW), 1);
    EXPECT_EQ(spoc3Command(Axis::X, Direction::CCW), 2);
    EXPECT_EQ(spoc3Command(Axis::X, Direction::CW), 3);
    EXPECT_EQ(spoc3Command(Axis::Y, Direction::CW), 4); // x-z plane: counter-clockwise is -Y
    EXPECT_EQ(spoc3Command(Axis::Y, Direction::CCW), 5);
    for (int c = 0; c < 6; ++c) {
        const ManeuverRequest r = spoc3Request(7, c);
        EXPECT_EQ(r.cube_id, 8);
        EXPECT_EQ(spoc3Command(r.axis, r.direction), c);
    }
    EXPECT_EQ(spoc3Chromosome({{3, Axis::Y, Direction::CCW, 0}}), (std::vector<int>{2, 5, -1}));
    // The evaluator's full length, 2 x cap + 1, padded with -1 after the end mark.
    EXPECT_EQ(spoc3Chromosome({{3, Axis::Y, Direction::CCW, 0}}, 2 * 3 + 1),
              (std::vector<int>{2, 5, -1, -1, -1, -1, -1}));
}

// A three-cube problem in a scratch directory, with the given problem.json (none when empty).
std::string writeProblem(const std::string& name, const std::string& problemJson)
{
    const std::string dir = ::testing::TempDir() + "/" + name;
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/initial.csv") << "index,x,y,z,type\n0,0,0,0,0\n1,1,0,0,1\n2,2,0,0,0\n";
    std::ofstream(dir + "/target.csv") << "index,x,y,z,type\n0,0,1,0,0\n1,1,1,0,1\n2,2,1,0,0\n";
    if (!problemJson.empty())
        std::ofstream(dir + "/problem.json") << problemJson;
    else
        std::filesystem::remove(dir + "/problem.json");
    return dir;
}

TEST(Spoc3, ProblemFileGivesTheCapTypesAndOffsetAndIsChecked)
{
    const Spoc3Load ok = loadSpoc3(
        writeProblem("p-ok", R"({"max_cmds": 40, "num_cubes": 3, "num_cube_types": 2, "fitness_offset": 0.1})"));
    ASSERT_TRUE(ok.problem.has_value());
    EXPECT_EQ(ok.problem->command_cap, 40);
    EXPECT_EQ(ok.problem->cube_types, 2);
    EXPECT_DOUBLE_EQ(ok.problem->fitness_offset, 0.1);
    EXPECT_TRUE(ok.problem->has_problem_file);
    // The official normalisation: doing nothing scores 0, everything placed with no command 1.
    EXPECT_NEAR(spoc3Score(0, 3, 0, 40, 0.1), 0.0, 1e-12);
    EXPECT_NEAR(spoc3Score(3, 3, 0, 40, 0.1), 1.0, 1e-12);
    EXPECT_NEAR(spoc3Score(3, 3, 20, 40, 0.1), (0.9 + 0.05 - 0.1) / 0.9, 1e-12);

    const Spoc3Load none = loadSpoc3(writeProblem("p-none", ""));
    ASSERT_TRUE(none.problem.has_value());
    EXPECT_EQ(none.problem->command_cap, 0);
    EXPECT_FALSE(none.problem->has_problem_file);

    const Spoc3Load wrong = loadSpoc3(
        writeProblem("p-wrong", R"({"max_cmds": 40, "num_cubes": 4, "num_cube_types": 2, "fitness_offset": 0.1})"));
    EXPECT_FALSE(wrong.problem.has_value());
    ASSERT_EQ(wrong.errors.size(), 1u);
    EXPECT_EQ(wrong.errors[0].where.field, "num_cubes");
    EXPECT_NE(wrong.errors[0].format().find("problem.json"), std::string::npos) << wrong.errors[0].format();

    const Spoc3Load bad = loadSpoc3(writeProblem("p-bad", R"({"max_cmds": 0, "num_cubes": 3, "num_cube_types": 2})"));
    EXPECT_FALSE(bad.problem.has_value());
    ASSERT_EQ(bad.errors.size(), 2u);
    EXPECT_EQ(bad.errors[0].where.field, "max_cmds");
    EXPECT_EQ(bad.errors[1].where.field, "fitness_offset");
}

TEST(Spoc3, EveryRotationOfEveryCubeResolvesAsCoreDoes)
{
    // Property over random shapes: for every cube and all six commands, SpOC-3's order and core's
    // resolve() agree on legality and on the destination.
    std::mt19937 rng(99);
    for (int k = 0; k < 20; ++k) {
        const Lattice l = test::randomShape(25, rng);
        std::vector<Cell> cells;
        for (const Cube& c : l.cubes()) cells.push_back({c.cell.x, c.cell.y, c.cell.z});
        for (std::size_t s = 0; s < cells.size(); ++s)
            for (int cmd = 0; cmd < 6; ++cmd) {
                Spoc3Resolver sp(cells);
                const bool moved = sp.apply(static_cast<int>(s), cmd);
                const Resolution res = resolve(l, spoc3Request(static_cast<int>(s), cmd));
                ASSERT_EQ(moved, res.ok()) << "shape " << k << " cube " << s << " command " << cmd;
                if (moved) {
                    const Cell p = sp.positions()[s];
                    EXPECT_EQ((Vec3i{p.x, p.y, p.z}), res.maneuver->to);
                }
            }
    }
}

TEST(Spoc3, IssIsPlannedAndItsChromosomeReplaysInSpoc3Order)
{
    const Spoc3Load load = loadSpoc3(kSpoc3Dir + "/ISS");
    if (!load.problem) GTEST_SKIP() << "no SpOC-3 data at " << kSpoc3Dir;
    const Spoc3Problem& p = *load.problem;
    ASSERT_EQ(p.initial.size(), 148u);
    ASSERT_EQ(p.command_cap, 6000);
    PlanOptions o;
    o.use_types = true;
    o.move_cap = p.command_cap;
    o.time_s = 10;
    const PlanResult r = plan(p.initial, p.target, o);
    EXPECT_EQ(test::checkPlan(p.initial, r, true, false), "");
    EXPECT_LE(static_cast<int>(r.steps.size()), p.command_cap);

    const Csv initial = readCsv(kSpoc3Dir + "/ISS/initial.csv");
    const Csv target = readCsv(kSpoc3Dir + "/ISS/target.csv");
    const std::vector<int> chromosome = spoc3Chromosome(r.steps);
    ASSERT_EQ(chromosome.back(), -1);
    Spoc3Resolver sp(initial.cells);
    int commands = 0, skipped = 0;
    for (std::size_t k = 0; chromosome[k] != -1; k += 2) {
        ++commands;
        skipped += !sp.apply(chromosome[k], chromosome[k + 1]);
    }
    EXPECT_EQ(skipped, 0);
    for (std::size_t k = 0; k < initial.cells.size(); ++k) {
        const Cube* c = r.final.find(static_cast<int>(k) + 1);
        ASSERT_NE(c, nullptr);
        const Cell q = sp.positions()[k];
        EXPECT_EQ((Vec3i{q.x, q.y, q.z}), c->cell) << "cube index " << k;
    }
    const int placed = placedCubes(sp.positions(), initial.types, target);
    const int placedAtStart = placedCubes(initial.cells, initial.types, target);
    EXPECT_EQ(placed, r.matched);
    const double offset = 0.9 * placedAtStart / 148.0 + 0.1;
    const double score = ((0.9 * placed / 148.0 + 0.1 * (1.0 - commands / 6000.0)) - offset) / (1.0 - offset);
    // The challenge's offset (problem.json) is the score of doing nothing by the README's rules.
    EXPECT_NEAR(p.fitness_offset, offset, 1e-12);
    EXPECT_EQ(p.cube_types, 3);
    EXPECT_NEAR(score, spoc3Score(r.matched, r.total, static_cast<int>(r.steps.size()), 6000, p.fitness_offset), 1e-12);
    RecordProperty("placed", placed);
    RecordProperty("commands", commands);
    std::printf("ISS: %d of 148 cubes placed with %d commands, score %.4f\n", placed, commands, score);
    EXPECT_EQ(placed, 148) << "every cube on a target cell of its type";
}

} // namespace
} // namespace evmc::core
