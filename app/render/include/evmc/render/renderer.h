// The OpenGL 3.3 core renderer of a Scene: one instanced draw call per mesh (proxy or detailed
// cubes, translucent cell markers) and the ground grid. It draws into whatever framebuffer is
// bound, so the viewport widget and the offscreen renderer of `evmc render` share it.
#pragma once

#include "evmc/render/camera.h"
#include "evmc/render/scene.h"

#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>

#include <cstdint>
#include <map>
#include <memory>

namespace evmc::app {

// What the last frame drew, for the benchmark.
struct RenderStats {
    int instances = 0;
    long long triangles = 0; // sent to GL, before GL culls those facing away
    int draw_calls = 0;
};

class Renderer : protected QOpenGLExtraFunctions {
public:
    Renderer();
    ~Renderer();
    // With a current 3.3 core context. False and `error` set when the shaders do not build.
    bool initialize(QString* error);
    // `pixels`: the framebuffer size in device pixels.
    void render(const Scene& scene, const Camera& camera, const QSize& pixels);
    // With the context current, before it goes away.
    void release();
    const RenderStats& stats() const { return stats_; }

private:
    // The index list of the triangles whose neighbour groups are in `groups`.
    struct Subset {
        std::unique_ptr<QOpenGLBuffer> indices;
        int index_count = 0;
    };
    struct Mesh {
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer instances{QOpenGLBuffer::VertexBuffer};
        std::vector<unsigned short> index; // every triangle, in mesh order
        std::vector<int> triangle_group;   // neighbour group of each triangle
        std::uint32_t groups = 0;          // the groups that have triangles
        std::map<std::uint32_t, Subset> subsets;
        int instance_capacity = 0;
    };
    // Consecutive instances in `data` that share a set of open groups.
    struct Run {
        std::uint32_t groups;
        int count;
    };
    void createMesh(Mesh& m, const std::vector<struct MeshVertex>& v);
    Subset& subset(Mesh& m, std::uint32_t groups);
    // Draws the cubes s.cubes[k] for k in `which` (nearest first) with mesh `m`.
    void drawCubes(Mesh& m, const Scene& s, const std::vector<int>& which);
    void drawInstances(Mesh& m, const std::vector<float>& data, const std::vector<Run>& runs);
    void drawGrid(const Scene& scene, const QMatrix4x4& viewProj);

    std::unique_ptr<QOpenGLShaderProgram> cubeShader_, lineShader_;
    Mesh proxy_, detailed_, farDetailed_, marker_;
    QOpenGLVertexArrayObject gridVao_;
    QOpenGLBuffer gridVertices_{QOpenGLBuffer::VertexBuffer};
    std::vector<float> scratch_;
    std::vector<int> order_, near_, far_;
    std::vector<float> depth_;
    std::vector<Run> runs_;
    RenderStats stats_;
    bool ready_ = false;
};

} // namespace evmc::app
