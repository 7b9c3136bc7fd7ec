// Renders a Scene to an image through an offscreen surface and a framebuffer object: the real
// renderer without a window (evmc render, bench-render, the pixel tests). Needs a display (X or
// Wayland, e.g. under xvfb-run) for the OpenGL context.
#pragma once

#include "evmc/render/overlay.h"
#include "evmc/render/renderer.h"

#include <QImage>
#include <QString>

#include <memory>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace evmc::app {

class OffscreenRenderer {
public:
    OffscreenRenderer();
    ~OffscreenRenderer();
    // False, with a translated reason, when no OpenGL 3.3 core context can be made.
    bool create(QString* error);
    // `samples`: multisampling (0 for exact colours).
    QImage render(const Scene& scene, const Camera& camera, const QSize& size, int samples = 4,
                  const OverlayOptions* overlay = nullptr);
    // Draws without reading back (for timing); finish() waits for the GPU.
    void draw(const Scene& scene, const Camera& camera, const QSize& size);
    void finish();
    QString glRenderer() const; // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    const RenderStats& stats() const { return renderer_.stats(); }

private:
    bool ensureFbo(const QSize& size, int samples);
    std::unique_ptr<QOffscreenSurface> surface_;
    std::unique_ptr<QOpenGLContext> context_;
    std::unique_ptr<QOpenGLFramebufferObject> fbo_;
    Renderer renderer_;
};

} // namespace evmc::app
