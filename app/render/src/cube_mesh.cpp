#include "evmc/render/cube_mesh.h"

#include "evmc/core/cube_geometry.h"

#include <cmath>

namespace evmc::app {

namespace {

constexpr float kMagnetInset = 0.43f; // magnets sit just inside the cube's edges
constexpr float kBodyHalf = 0.40f;    // the body box of the detailed cube

void addBox(std::vector<MeshVertex>& out, const QVector3D& c, const QVector3D& h, const QVector3D& colour,
            float material)
{
    for (int n = 0; n < 3; ++n) {
        for (int sign : {1, -1}) {
            // (u, v, n) cyclic gives u x v = +n, so the quad winds counter-clockwise seen from outside;
            // the -n face swaps u and v.
            int u = (n + 1) % 3, v = (n + 2) % 3;
            if (sign < 0) std::swap(u, v);
            QVector3D normal;
            normal[n] = float(sign);
            auto corner = [&](float su, float sv) {
                QVector3D p = c;
                p[n] += float(sign) * h[n];
                p[u] += su * h[u];
                p[v] += sv * h[v];
                return p;
            };
            const QVector3D q[4] = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
            // A face buried in the cube's body can never be seen: leave it out (a third of the
            // detailed cube's faces; vertex work is what limits software renderers).
            bool buried = true;
            for (const QVector3D& corner_point : q)
                for (int k = 0; k < 3; ++k) buried = buried && std::abs(corner_point[k]) < kBodyHalf - 1e-4f;
            if (buried) continue;
            for (int idx : {0, 1, 2, 0, 2, 3}) {
                MeshVertex m{};
                for (int k = 0; k < 3; ++k) {
                    m.position[k] = q[idx][k];
                    m.normal[k] = normal[k];
                    m.colour[k] = colour[k];
                }
                m.material = material;
                out.push_back(m);
            }
        }
    }
}

// A quad on the plane where coordinate `n` is `at` (outward normal along +n for sign > 0), spanning
// [lo, hi] in the two other coordinates, counter-clockwise seen from outside.
void addQuad(std::vector<MeshVertex>& out, int n, int sign, float at, const QVector3D& lo, const QVector3D& hi,
             const QVector3D& colour, float material)
{
    int u = (n + 1) % 3, v = (n + 2) % 3;
    if (sign < 0) std::swap(u, v);
    auto corner = [&](bool hu, bool hv) {
        QVector3D p;
        p[n] = at;
        p[u] = hu ? hi[u] : lo[u];
        p[v] = hv ? hi[v] : lo[v];
        return p;
    };
    const QVector3D q[4] = {corner(false, false), corner(true, false), corner(true, true), corner(false, true)};
    for (int idx : {0, 1, 2, 0, 2, 3}) {
        MeshVertex m{};
        for (int k = 0; k < 3; ++k) {
            m.position[k] = q[idx][k];
            m.normal[k] = k == n ? float(sign) : 0.0f;
            m.colour[k] = colour[k];
        }
        m.material = material;
        out.push_back(m);
    }
}

} // namespace

std::vector<MeshVertex> farDetailedCubeMesh()
{
    std::vector<MeshVertex> out;
    // Darker than the detailed frame bars: seen from afar the detailed cube's edges mix light bars
    // with dark connectors.
    const QVector3D frame(0.45f, 0.45f, 0.48f);
    constexpr float kFrame = 0.46f, kPanel = 0.465f, kStrip = 0.47f;
    // The magnets first and the frame box last, for early depth rejection.
    for (int id = 1; id <= core::kMagnetsPerCube; ++id) {
        const core::EdgeGeometry& g = core::edgeGeometry(id);
        const int a = core::axisIndex(g.axis);
        const core::Vec3i off = g.offset2;
        for (int n = 0; n < 3; ++n) {
            if (n == a || off[n] == 0) continue;
            const int across = 3 - a - n; // the other offset axis
            QVector3D lo, hi;
            lo[a] = -0.24f;
            hi[a] = 0.24f;
            lo[across] = off[across] > 0 ? 0.34f : -kStrip;
            hi[across] = off[across] > 0 ? kStrip : -0.34f;
            addQuad(out, n, off[n] > 0 ? 1 : -1, off[n] > 0 ? kStrip : -kStrip, lo, hi, {0.5f, 0.5f, 0.5f}, float(id));
        }
    }
    for (int n = 0; n < 3; ++n)
        for (int sign : {1, -1})
            addQuad(out, n, sign, float(sign) * kPanel, QVector3D(-0.33f, -0.33f, -0.33f),
                    QVector3D(0.33f, 0.33f, 0.33f), {1, 1, 1}, -1);
    addBox(out, {0, 0, 0}, {kFrame, kFrame, kFrame}, frame, 0);
    return out;
}

std::vector<MeshVertex> proxyCubeMesh()
{
    std::vector<MeshVertex> out;
    addBox(out, {0, 0, 0}, {0.47f, 0.47f, 0.47f}, {1, 1, 1}, -1);
    return out;
}

std::vector<MeshVertex> markerBoxMesh()
{
    std::vector<MeshVertex> out;
    addBox(out, {0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1, 1, 1}, -1);
    return out;
}

int neighbourGroup(const core::Vec3i& d)
{
    const int index = (d.x + 1) * 9 + (d.y + 1) * 3 + (d.z + 1); // 13 is the cell itself
    return index < 13 ? index : index - 1;
}

core::Vec3i groupOffset(int group)
{
    const int index = group < 13 ? group : group + 1;
    return {index / 9 - 1, (index / 3) % 3 - 1, index % 3 - 1};
}

std::vector<int> triangleGroups(const std::vector<MeshVertex>& mesh)
{
    std::vector<int> groups;
    groups.reserve(mesh.size() / 3);
    for (std::size_t t = 0; t + 2 < mesh.size(); t += 3) {
        core::Vec3i d;
        for (int k = 0; k < 3; ++k) {
            const float c = (mesh[t].position[k] + mesh[t + 1].position[k] + mesh[t + 2].position[k]) / 3;
            d[k] = c > 0.28f ? 1 : c < -0.28f ? -1 : 0;
        }
        // A triangle through the centre (none of the meshes has one) goes with the +y face.
        groups.push_back(d == core::Vec3i{0, 0, 0} ? neighbourGroup({0, 1, 0}) : neighbourGroup(d));
    }
    return groups;
}

QVector3D magnetCentre(int id)
{
    const core::EdgeGeometry& g = core::edgeGeometry(id);
    return QVector3D(float(g.offset2.x), float(g.offset2.y), float(g.offset2.z)) * (kMagnetInset);
}

std::vector<MeshVertex> detailedCubeMesh()
{
    std::vector<MeshVertex> out;
    const QVector3D frame(0.72f, 0.72f, 0.74f), connector(0.22f, 0.22f, 0.25f);
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1})
                addBox(out, QVector3D(float(sx), float(sy), float(sz)) * 0.41f, {0.085f, 0.085f, 0.085f}, connector, 0);
    for (int id = 1; id <= core::kMagnetsPerCube; ++id) {
        const core::EdgeGeometry& g = core::edgeGeometry(id);
        const int a = core::axisIndex(g.axis);
        const QVector3D centre = magnetCentre(id);
        // The frame bar from connector to connector; the thicker magnet sits on its middle. One
        // bar rather than two pieces: fewer triangles, which is what software renderers pay for.
        QVector3D bar(0.05f, 0.05f, 0.05f);
        bar[a] = 0.33f;
        addBox(out, centre, bar, frame, 0);
        QVector3D h(0.065f, 0.065f, 0.065f);
        h[a] = 0.24f;
        addBox(out, centre, h, {0.5f, 0.5f, 0.5f}, float(id));
    }
    // The body, in the instance colour, last: the parts in front of it are then already in the
    // depth buffer, so its hidden fragments are rejected before shading.
    addBox(out, {0, 0, 0}, {kBodyHalf + 2e-4f, kBodyHalf + 2e-4f, kBodyHalf + 2e-4f}, {1, 1, 1}, -1);
    return out;
}

} // namespace evmc::app
