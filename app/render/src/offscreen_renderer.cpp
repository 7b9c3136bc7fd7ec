#include "evmc/render/offscreen_renderer.h"

#include <QCoreApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>

namespace evmc::app {

OffscreenRenderer::OffscreenRenderer() = default;

OffscreenRenderer::~OffscreenRenderer()
{
    if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
        renderer_.release();
        fbo_.reset();
        context_->doneCurrent();
    }
}

bool OffscreenRenderer::create(QString* error)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    context_ = std::make_unique<QOpenGLContext>();
    context_->setFormat(format);
    if (!context_->create() || context_->format().version() < qMakePair(3, 3)) {
        if (error)
            *error = QCoreApplication::translate("evmc::app::Renderer", "cannot create an OpenGL 3.3 core context");
        return false;
    }
    surface_ = std::make_unique<QOffscreenSurface>();
    surface_->setFormat(context_->format());
    surface_->create();
    if (!surface_->isValid() || !context_->makeCurrent(surface_.get())) {
        if (error)
            *error = QCoreApplication::translate("evmc::app::Renderer", "cannot make the OpenGL context current");
        return false;
    }
    return renderer_.initialize(error);
}

bool OffscreenRenderer::ensureFbo(const QSize& size, int samples)
{
    if (fbo_ && fbo_->size() == size && fbo_->format().samples() == samples) return true;
    QOpenGLFramebufferObjectFormat f;
    f.setAttachment(QOpenGLFramebufferObject::Depth);
    f.setSamples(samples);
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(size, f);
    return fbo_->isValid();
}

void OffscreenRenderer::draw(const Scene& scene, const Camera& camera, const QSize& size)
{
    context_->makeCurrent(surface_.get());
    if (!ensureFbo(size, 0)) return;
    fbo_->bind();
    renderer_.render(scene, camera, size);
}

void OffscreenRenderer::finish()
{
    context_->makeCurrent(surface_.get());
    context_->functions()->glFinish();
}

QImage OffscreenRenderer::render(const Scene& scene, const Camera& camera, const QSize& size, int samples,
                                 const OverlayOptions* overlay)
{
    context_->makeCurrent(surface_.get());
    if (!ensureFbo(size, samples)) return {};
    fbo_->bind();
    renderer_.render(scene, camera, size);
    fbo_->release();
    QImage image = fbo_->toImage().convertToFormat(QImage::Format_RGB32);
    if (overlay) {
        QPainter p(&image);
        drawOverlay(p, scene, camera, size, *overlay);
    }
    return image;
}

QString OffscreenRenderer::glRenderer() const
{
    if (!context_) return {};
    context_->makeCurrent(surface_.get());
    return QString::fromLatin1(reinterpret_cast<const char*>(context_->functions()->glGetString(GL_RENDERER)));
}

} // namespace evmc::app
