#include "evmc/render/overlay.h"

#include <QCoreApplication>

#include <algorithm>

namespace evmc::app {

namespace {

void label(QPainter& p, const QPointF& at, const QString& text, const QColor& back)
{
    const QFontMetrics fm(p.font());
    const QRectF r(at.x() - fm.horizontalAdvance(text) / 2.0 - 3, at.y() - fm.height() / 2.0, fm.horizontalAdvance(text) + 6, fm.height());
    p.setPen(Qt::NoPen);
    p.setBrush(back);
    p.drawRoundedRect(r, 3, 3);
    p.setPen(Qt::white);
    p.drawText(r, Qt::AlignCenter, text);
}

void drawGizmo(QPainter& p, const Camera& camera, const QSize& size)
{
    const QMatrix4x4 v = camera.view();
    const QPointF origin(48, size.height() - 48);
    struct Axis { QVector3D dir; QColor colour; const char* name; };
    Axis axes[] = {{{1, 0, 0}, QColor(230, 70, 70), "X"}, {{0, 1, 0}, QColor(80, 210, 80), "Y"}, {{0, 0, 1}, QColor(80, 130, 255), "Z"}};
    // Farthest first so the nearest axis is drawn on top.
    std::sort(std::begin(axes), std::end(axes), [&](const Axis& a, const Axis& b) { return v.mapVector(a.dir).z() < v.mapVector(b.dir).z(); });
    // Opaque colours only: the viewport's framebuffer alpha must stay 1 (it is composited).
    p.setBrush(QColor(30, 34, 42));
    p.setPen(Qt::NoPen);
    p.drawEllipse(origin, 42, 42);
    for (const Axis& a : axes) {
        const QVector3D d = v.mapVector(a.dir);
        const QPointF tip = origin + QPointF(d.x(), -d.y()) * 32;
        p.setPen(QPen(a.colour, 2.5));
        p.drawLine(origin, tip);
        p.drawText(QRectF(tip.x() - 8, tip.y() - 8, 16, 16), Qt::AlignCenter, QString::fromLatin1(a.name));
    }
}

} // namespace

void drawOverlay(QPainter& p, const Scene& scene, const Camera& camera, const QSize& size, const OverlayOptions& o)
{
    p.setRenderHint(QPainter::Antialiasing);
    if (o.magnetIds) {
        QFont f = p.font();
        f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
        p.setFont(f);
        for (const CubeInstance& c : scene.cubes) {
            if (!o.magnetCubes.empty() && !o.magnetCubes.contains(c.id)) continue;
            for (int m = 1; m <= 12; ++m) {
                // Only magnets on edges turned towards the viewer: the far ones would be labels on
                // top of the cube, pointing at nothing visible.
                // An edge shows when either of its two faces is turned towards the viewer.
                const QVector3D at = c.model.map(magnetCentre(m));
                const QVector3D offset = magnetCentre(m);
                bool facing = false;
                for (int k = 0; k < 3; ++k) {
                    if (offset[k] == 0) continue;
                    QVector3D n;
                    n[k] = offset[k];
                    facing = facing || QVector3D::dotProduct(c.model.mapVector(n), camera.eye() - at) > 0;
                }
                if (!facing) continue;
                const QVector3D s = camera.project(c.model.map(magnetCentre(m) * 1.12f), size);
                if (s.z() < 0 || s.z() > 1) continue;
                const float pol = c.polarity[m - 1];
                const QString text = pol > 0 ? QStringLiteral("%1+").arg(m) : pol < 0 ? QStringLiteral("%1-").arg(m) : QString::number(m);
                const QColor back = pol > 0 ? QColor(180, 30, 25) : pol < 0 ? QColor(30, 70, 200) : QColor(60, 60, 60);
                label(p, QPointF(s.x(), s.y()), text, back);
            }
        }
        p.setFont(QFont());
    }
    if (o.cubeIds) {
        for (const CubeInstance& c : scene.cubes) {
            const QVector3D s = camera.project(c.model.map(QVector3D(0, 0, 0)), size);
            if (s.z() < 0 || s.z() > 1) continue;
            label(p, QPointF(s.x(), s.y()), QString::number(c.id), QColor(20, 20, 20));
        }
    }
    if (o.axisGizmo) drawGizmo(p, camera, size);
}

} // namespace evmc::app
