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

#include <memory>

namespace evmc::app {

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

private:
    struct Mesh {
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer instances{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
        int instanceCapacity = 0;
    };
    void createMesh(Mesh& m, const std::vector<struct MeshVertex>& v);
    void drawInstances(Mesh& m, const std::vector<float>& data, int count);
    void drawGrid(const Scene& scene, const QMatrix4x4& viewProj);

    std::unique_ptr<QOpenGLShaderProgram> cubeShader_, lineShader_;
    Mesh proxy_, detailed_, marker_;
    QOpenGLVertexArrayObject gridVao_;
    QOpenGLBuffer gridVertices_{QOpenGLBuffer::VertexBuffer};
    std::vector<float> scratch_;
    std::vector<int> order_;
    std::vector<float> depth_;
    bool ready_ = false;
};

} // namespace evmc::app
