#include "evmc/render/renderer.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <map>

namespace evmc::app {

namespace {

constexpr int kInstanceFloats = 16 + 4 + 12 + 4; // model, colour, polarities, glow

const char* kCubeVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColour;
layout(location = 3) in float aMaterial;
layout(location = 4) in mat4 iModel;
layout(location = 8) in vec4 iColour;
layout(location = 9) in vec4 iPolarity0;
layout(location = 10) in vec4 iPolarity1;
layout(location = 11) in vec4 iPolarity2;
layout(location = 12) in vec4 iGlow;
uniform mat4 uViewProj;
uniform vec3 uPositive;
uniform vec3 uNegative;
uniform vec3 uOff;
out vec3 vNormal;
out vec4 vColour;
out vec4 vGlow;
void main() {
    gl_Position = uViewProj * iModel * vec4(aPosition, 1.0);
    vNormal = mat3(iModel) * aNormal;
    vGlow = iGlow;
    if (aMaterial < -0.5) {
        vColour = iColour;
    } else if (aMaterial < 0.5) {
        vColour = vec4(aColour, iColour.a);
    } else {
        // Select magnet m's polarity with comparisons and dot products: dynamic indexing makes
        // software rasterizers (llvmpipe) much slower per vertex.
        float m = floor(aMaterial + 0.5) - 1.0;
        float p = dot(iPolarity0, vec4(equal(vec4(m), vec4(0.0, 1.0, 2.0, 3.0))))
                + dot(iPolarity1, vec4(equal(vec4(m), vec4(4.0, 5.0, 6.0, 7.0))))
                + dot(iPolarity2, vec4(equal(vec4(m), vec4(8.0, 9.0, 10.0, 11.0))));
        vColour = vec4(p > 0.5 ? uPositive : (p < -0.5 ? uNegative : uOff), 1.0);
        vGlow.a *= 0.3; // a highlight must not hide a magnet's polarity
    }
})";

const char* kCubeFragment = R"(#version 330 core
in vec3 vNormal;
in vec4 vColour;
in vec4 vGlow;
out vec4 fragColour;
void main() {
    vec3 n = normalize(vNormal);
    float light = 0.62 + 0.30 * max(dot(n, normalize(vec3(0.45, 0.8, 0.35))), 0.0)
                       + 0.08 * max(dot(n, normalize(vec3(-0.5, 0.2, -0.6))), 0.0);
    vec3 c = mix(vColour.rgb * light, vGlow.rgb, vGlow.a);
    fragColour = vec4(c, vColour.a);
})";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColour;
uniform mat4 uViewProj;
out vec3 vColour;
void main() { gl_Position = uViewProj * vec4(aPosition, 1.0); vColour = aColour; })";

const char* kLineFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColour;
void main() { fragColour = vec4(vColour, 1.0); })";

void appendInstance(std::vector<float>& out, const QMatrix4x4& model, const QVector4D& colour,
                    const std::array<float, 12>& polarity, const QVector4D& glow)
{
    const float* m = model.constData(); // column-major, as GL wants
    out.insert(out.end(), m, m + 16);
    for (int k = 0; k < 4; ++k) out.push_back(colour[k]);
    out.insert(out.end(), polarity.begin(), polarity.end());
    for (int k = 0; k < 4; ++k) out.push_back(glow[k]);
}

} // namespace

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

bool Renderer::initialize(QString* error)
{
    initializeOpenGLFunctions();
    auto build = [&](std::unique_ptr<QOpenGLShaderProgram>& p, const char* vs, const char* fs) {
        p = std::make_unique<QOpenGLShaderProgram>();
        if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, vs) ||
            !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fs) || !p->link()) {
            if (error)
                *error = QCoreApplication::translate("evmc::app::Renderer", "the OpenGL shaders do not build: %1")
                             .arg(p->log());
            return false;
        }
        return true;
    };
    if (!build(cubeShader_, kCubeVertex, kCubeFragment) || !build(lineShader_, kLineVertex, kLineFragment))
        return false;
    createMesh(proxy_, proxyCubeMesh());
    createMesh(detailed_, detailedCubeMesh());
    createMesh(farDetailed_, farDetailedCubeMesh());
    createMesh(marker_, markerBoxMesh());
    gridVao_.create();
    gridVertices_.create();
    ready_ = true;
    return true;
}

void Renderer::createMesh(Mesh& m, const std::vector<MeshVertex>& triangles)
{
    // Indexed: each corner shared by a face's two triangles is shaded once, a third fewer vertex
    // shader runs (which is what software renderers spend their time on).
    std::vector<MeshVertex> v;
    static_assert(sizeof(MeshVertex) == 10 * sizeof(float), "MeshVertex is read as ten floats");
    std::map<std::vector<float>, GLushort> seen;
    m.index.clear();
    for (const MeshVertex& t : triangles) {
        const float* f = t.position;
        std::vector<float> key(f, f + sizeof(MeshVertex) / sizeof(float));
        auto [it, added] = seen.emplace(std::move(key), GLushort(v.size()));
        if (added) v.push_back(t);
        m.index.push_back(it->second);
    }
    m.triangle_group = triangleGroups(triangles);
    m.groups = 0;
    for (int g : m.triangle_group) m.groups |= 1u << g;
    m.subsets.clear();
    m.vao.create();
    m.vao.bind();
    m.vertices.create();
    m.vertices.bind();
    m.vertices.allocate(v.data(), int(v.size() * sizeof(MeshVertex)));
    const int stride = sizeof(MeshVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, material)));
    m.instances.create();
    m.instances.setUsagePattern(QOpenGLBuffer::StreamDraw);
    m.instances.bind();
    for (int loc = 4; loc <= 12; ++loc) {
        glEnableVertexAttribArray(GLuint(loc));
        glVertexAttribDivisor(GLuint(loc), 1);
    }
    m.vao.release();
}

Renderer::Subset& Renderer::subset(Mesh& m, std::uint32_t groups)
{
    auto [it, added] = m.subsets.try_emplace(groups);
    Subset& sub = it->second;
    if (!added) return sub;
    // The mesh's order is kept (the body last, so what sits in front of it is drawn first).
    std::vector<GLushort> index;
    for (std::size_t t = 0; t < m.triangle_group.size(); ++t)
        if (groups & (1u << m.triangle_group[t]))
            index.insert(index.end(), m.index.begin() + long(3 * t), m.index.begin() + long(3 * t + 3));
    sub.indices = std::make_unique<QOpenGLBuffer>(QOpenGLBuffer::IndexBuffer);
    sub.indices->create();
    sub.indices->bind();
    sub.indices->allocate(index.data(), int(index.size() * sizeof(GLushort)));
    sub.index_count = int(index.size());
    return sub;
}

void Renderer::drawInstances(Mesh& m, const std::vector<float>& data, const std::vector<Run>& runs)
{
    if (data.empty()) return;
    m.vao.bind();
    m.instances.bind();
    const int bytes = int(data.size() * sizeof(float));
    const int count = int(data.size() / kInstanceFloats);
    if (count > m.instance_capacity) {
        m.instances.allocate(data.data(), bytes);
        m.instance_capacity = count;
    } else {
        m.instances.write(0, data.data(), bytes);
    }
    // One draw per set of open groups, each with only the triangles that can be seen; the instance
    // attributes are pointed at the run's first instance (GL 3.3 has no base instance).
    const int istride = kInstanceFloats * sizeof(float);
    std::size_t first = 0;
    for (const Run& r : runs) {
        Subset& sub = subset(m, r.groups & m.groups);
        m.instances.bind();
        for (int loc = 4; loc <= 12; ++loc)
            glVertexAttribPointer(GLuint(loc), 4, GL_FLOAT, GL_FALSE, istride,
                                  reinterpret_cast<void*>(first * istride + std::size_t(loc - 4) * 4 * sizeof(float)));
        if (sub.index_count > 0) {
            sub.indices->bind();
            glDrawElementsInstanced(GL_TRIANGLES, sub.index_count, GL_UNSIGNED_SHORT, nullptr, r.count);
            stats_.triangles += 1LL * sub.index_count / 3 * r.count;
            ++stats_.draw_calls;
        }
        stats_.instances += r.count;
        first += std::size_t(r.count);
    }
    m.vao.release();
}

void Renderer::drawGrid(const Scene& s, const QMatrix4x4& viewProj)
{
    std::vector<float> v;
    const int n = s.grid_half_extent;
    const float y = s.ground_y - 0.001f;
    const float cx = std::floor(s.grid_centre.x()) + 0.5f, cz = std::floor(s.grid_centre.z()) + 0.5f;
    auto line = [&](QVector3D a, QVector3D b, QVector3D c) {
        for (const QVector3D& p : {a, b}) {
            v.insert(v.end(), {p.x(), p.y(), p.z(), c.x(), c.y(), c.z()});
        }
    };
    const QVector3D grey(0.42f, 0.45f, 0.50f);
    const float fn = float(n);
    for (int k = -n; k <= n; ++k) {
        const float fk = float(k);
        line({cx + fk, y, cz - fn}, {cx + fk, y, cz + fn}, grey);
        line({cx - fn, y, cz + fk}, {cx + fn, y, cz + fk}, grey);
    }
    // The world axes through the origin cell's corner, in the usual red, green, blue.
    line({-0.5f, y + 0.002f, -0.5f}, {2.5f, y + 0.002f, -0.5f}, {0.9f, 0.2f, 0.2f});
    line({-0.5f, y, -0.5f}, {-0.5f, y + 3.0f, -0.5f}, {0.2f, 0.8f, 0.2f});
    line({-0.5f, y + 0.002f, -0.5f}, {-0.5f, y + 0.002f, 2.5f}, {0.25f, 0.45f, 1.0f});
    lineShader_->bind();
    lineShader_->setUniformValue("uViewProj", viewProj);
    gridVao_.bind();
    gridVertices_.bind();
    gridVertices_.allocate(v.data(), int(v.size() * sizeof(float)));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glDrawArrays(GL_LINES, 0, GLsizei(v.size() / 6));
    gridVao_.release();
}

void Renderer::drawCubes(Mesh& mesh, const Scene& s, const std::vector<int>& which)
{
    // Grouped by open groups, each group in the order of its nearest cube, which keeps the order
    // mostly front to back.
    std::map<std::uint32_t, int> bucketOf;
    std::vector<std::vector<int>> buckets;
    for (int k : which) {
        const std::uint32_t g = s.cubes[k].open_groups & mesh.groups;
        if (g == 0) continue;
        auto [it, added] = bucketOf.try_emplace(g, int(buckets.size()));
        if (added) buckets.emplace_back();
        buckets[it->second].push_back(k);
    }
    scratch_.clear();
    scratch_.reserve(which.size() * kInstanceFloats);
    runs_.clear();
    for (const auto& [groups, b] : bucketOf) runs_.push_back({groups, 0});
    std::sort(runs_.begin(), runs_.end(),
              [&](const Run& a, const Run& b) { return bucketOf[a.groups] < bucketOf[b.groups]; });
    for (Run& r : runs_) {
        const std::vector<int>& bucket = buckets[bucketOf[r.groups]];
        r.count = int(bucket.size());
        for (int k : bucket) {
            const CubeInstance& c = s.cubes[k];
            appendInstance(scratch_, c.model, c.colour, c.polarity, c.glow);
        }
    }
    drawInstances(mesh, scratch_, runs_);
}

void Renderer::render(const Scene& s, const Camera& camera, const QSize& pixels)
{
    if (!ready_) return;
    // QPainter (the overlay in the viewport) leaves its own GL state behind; start from known state.
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glViewport(0, 0, pixels.width(), pixels.height());
    glClearColor(s.background.redF(), s.background.greenF(), s.background.blueF(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    const QMatrix4x4 viewProj = camera.projection(pixels) * camera.view();

    cubeShader_->bind();
    cubeShader_->setUniformValue("uViewProj", viewProj);
    cubeShader_->setUniformValue("uPositive", palette::positive);
    cubeShader_->setUniformValue("uNegative", palette::negative);
    cubeShader_->setUniformValue("uOff", palette::off);
    stats_ = {};
    // Nearest first, so the depth test rejects hidden fragments before they are shaded (a large
    // lattice is mostly cubes behind cubes).
    order_.resize(s.cubes.size());
    depth_.resize(s.cubes.size());
    const QVector3D eye = camera.eye();
    for (std::size_t k = 0; k < s.cubes.size(); ++k) {
        order_[k] = int(k);
        const QVector3D at = s.cubes[k].model.column(3).toVector3D();
        depth_[k] = (at - eye).lengthSquared();
    }
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return depth_[a] < depth_[b]; });
    if (s.fidelity == Fidelity::Proxy) {
        drawCubes(proxy_, s, order_);
    } else {
        // A cube less than kFarPixels tall on screen gets the far mesh: with its magnets a few
        // pixels wide, the detailed mesh's bars and connectors would be sub-pixel triangles (which
        // a software rasterizer pays for as much as large ones).
        constexpr float kFarPixels = 20.0f;
        const float pixelsAtUnitDistance =
            float(pixels.height()) / (2.0f * std::tan(qDegreesToRadians(camera.fovy_deg) / 2));
        const float farFrom2 = (pixelsAtUnitDistance / kFarPixels) * (pixelsAtUnitDistance / kFarPixels);
        near_.clear();
        far_.clear();
        for (int k : order_) (depth_[k] > farFrom2 ? far_ : near_).push_back(k);
        drawCubes(detailed_, s, near_);
        drawCubes(farDetailed_, s, far_);
    }

    if (s.grid) drawGrid(s, viewProj);

    if (!s.markers.empty()) {
        // Each marked cell's 12 edges as thin opaque bars, depth-tested like the cubes.
        cubeShader_->bind();
        scratch_.clear();
        const std::array<float, 12> none{};
        constexpr float kBar = 0.035f;
        int bars = 0;
        for (const CellMarker& m : s.markers) {
            const float h = m.around_cube ? 0.53f : 0.47f;
            for (int a = 0; a < 3; ++a)
                for (float s1 : {-1.0f, 1.0f})
                    for (float s2 : {-1.0f, 1.0f}) {
                        QVector3D at = m.centre, scale(kBar, kBar, kBar);
                        at[(a + 1) % 3] += s1 * h;
                        at[(a + 2) % 3] += s2 * h;
                        scale[a] = 2 * h + kBar;
                        QMatrix4x4 t;
                        t.translate(at);
                        t.scale(scale);
                        appendInstance(scratch_, t, QVector4D(m.colour.toVector3D(), 1.0f), none, QVector4D());
                        ++bars;
                    }
        }
        drawInstances(marker_, scratch_, {{kAllGroups, bars}});
        // The light fill of empty cells after everything opaque, without writing depth, so the
        // cubes behind show; cells with a cube in them get none.
        scratch_.clear();
        int fills = 0;
        for (const CellMarker& m : s.markers) {
            if (m.around_cube) continue;
            QMatrix4x4 t;
            t.translate(m.centre);
            t.scale(0.94f);
            appendInstance(scratch_, t, m.colour, none, QVector4D());
            ++fills;
        }
        if (fills > 0) {
            glEnable(GL_BLEND);
            // The destination alpha stays 1: the viewport's framebuffer is composited with its alpha,
            // and a translucent alpha there would show as false colours.
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
            glDepthMask(GL_FALSE);
            drawInstances(marker_, scratch_, {{kAllGroups, fills}});
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
        }
    }
    cubeShader_->release();
    // QPainter draws over this (overlay) and expects neither culling nor depth testing.
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

void Renderer::release()
{
    if (!ready_) return;
    for (Mesh* m : {&proxy_, &detailed_, &farDetailed_, &marker_}) {
        m->vao.destroy();
        m->vertices.destroy();
        for (auto& [groups, sub] : m->subsets) sub.indices->destroy();
        m->subsets.clear();
        m->instances.destroy();
    }
    gridVao_.destroy();
    gridVertices_.destroy();
    cubeShader_.reset();
    lineShader_.reset();
    ready_ = false;
}

} // namespace evmc::app
