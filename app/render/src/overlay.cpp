#include "evmc/render/overlay.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace evmc::app {

namespace {

struct Label {
    QPointF anchor;
    QString text;
    QColor back;
    float depth; // distance from the eye, for nearest first
};

QRectF labelRect(const QFontMetrics& fm, const QPointF& centre, const QString& text)
{
    const qreal w = fm.horizontalAdvance(text) + 6, h = fm.height();
    return {centre.x() - w / 2, centre.y() - h / 2, w, h};
}

// Places the labels nearest first: at the anchor, else beside it (above, below, left, right), else
// not at all.
void drawLabels(QPainter& p, std::vector<Label>& labels, std::vector<PlacedLabel>& out)
{
    std::stable_sort(labels.begin(), labels.end(), [](const Label& a, const Label& b) { return a.depth < b.depth; });
    const QFontMetrics fm(p.font());
    std::vector<QRectF> placed;
    for (const Label& l : labels) {
        const QRectF at = labelRect(fm, l.anchor, l.text);
        const QPointF offsets[] = {
            {0, 0}, {0, -at.height() - 2}, {0, at.height() + 2}, {-at.width() - 2, 0}, {at.width() + 2, 0}};
        for (const QPointF& d : offsets) {
            const QRectF r = at.translated(d);
            bool free = true;
            for (const QRectF& q : placed) free = free && !r.adjusted(-1, -1, 1, 1).intersects(q);
            if (!free) continue;
            placed.push_back(r);
            out.push_back({l.text, r});
            if (d != QPointF(0, 0)) {
                p.setPen(QPen(l.back.lighter(150), 1));
                p.drawLine(l.anchor, r.center() - d * 0.5);
            }
            p.setPen(Qt::NoPen);
            p.setBrush(l.back);
            p.drawRoundedRect(r, 3, 3);
            p.setPen(Qt::white);
            p.drawText(r, Qt::AlignCenter, l.text);
            break;
        }
    }
}

core::Vec3i cellOf(const QVector3D& w)
{
    return {int(std::floor(w.x() + 0.5f)), int(std::floor(w.y() + 0.5f)), int(std::floor(w.z() + 0.5f))};
}

void drawGizmo(QPainter& p, const Camera& camera, const QSize& size)
{
    const QMatrix4x4 v = camera.view();
    const QPointF origin(48, size.height() - 48);
    struct Axis {
        QVector3D dir;
        QColor colour;
        const char* name;
    };
    Axis axes[] = {{{1, 0, 0}, QColor(230, 70, 70), "X"},
                   {{0, 1, 0}, QColor(80, 210, 80), "Y"},
                   {{0, 0, 1}, QColor(80, 130, 255), "Z"}};
    // Farthest first so the nearest axis is drawn on top.
    std::sort(std::begin(axes), std::end(axes),
              [&](const Axis& a, const Axis& b) { return v.mapVector(a.dir).z() < v.mapVector(b.dir).z(); });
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

bool pointVisible(const core::Lattice& lattice, const std::set<int>& loose, const core::Vec3i& ownCell,
                  const QVector3D& from, const QVector3D& eye)
{
    // A walk through the cells the segment crosses (Amanatides and Woo), as far as the eye or the
    // lattice's bounds, whichever comes first.
    const auto b = lattice.bounds();
    if (!b) return true;
    const QVector3D d = eye - from;
    const float length = d.length();
    if (length < 1e-6f) return true;
    const QVector3D dir = d / length;
    core::Vec3i cell = cellOf(from), step;
    float tMax[3], tDelta[3];
    for (int k = 0; k < 3; ++k) {
        step[k] = dir[k] > 0 ? 1 : -1;
        const float boundary = float(cell[k]) + 0.5f * float(step[k]);
        tDelta[k] = std::abs(dir[k]) > 1e-9f ? 1.0f / std::abs(dir[k]) : std::numeric_limits<float>::infinity();
        tMax[k] = std::abs(dir[k]) > 1e-9f ? (boundary - from[k]) / dir[k] : std::numeric_limits<float>::infinity();
    }
    for (int guard = 0; guard < 100000; ++guard) {
        if (cell != ownCell) {
            if (const int id = lattice.idAt(cell); id != 0 && !loose.contains(id)) return false;
        }
        const int k = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
        if (tMax[k] > length) return true;
        cell[k] += step[k];
        tMax[k] += tDelta[k];
        // Leaving the lattice's box on the way to the eye: nothing further can be in the way.
        if ((step[k] > 0 && cell[k] > b->second[k]) || (step[k] < 0 && cell[k] < b->first[k])) return true;
    }
    return true;
}

std::vector<PlacedLabel> drawOverlay(QPainter& p, const Scene& scene, const Camera& camera, const QSize& size,
                                     const OverlayOptions& o)
{
    std::vector<PlacedLabel> drawn;
    p.setRenderHint(QPainter::Antialiasing);
    const QVector3D eye = camera.eye();
    auto visible = [&](const CubeInstance& c, const QVector3D& at) {
        if (!o.occluders || o.loose.contains(c.id)) return true;
        const core::Cube* cube = o.occluders->find(c.id);
        return !cube || pointVisible(*o.occluders, o.loose, cube->cell, at, eye);
    };
    // A face of a cube can be seen when it is turned towards the eye and not against a neighbour.
    auto faceOpen = [&](const CubeInstance& c, const QVector3D& bodyNormal) {
        const QVector3D n = c.model.mapVector(bodyNormal);
        const QVector3D centre = c.model.map(bodyNormal * 0.5f);
        if (QVector3D::dotProduct(n, eye - centre) <= 0) return false;
        if (!o.occluders || o.loose.contains(c.id)) return true;
        const core::Cube* cube = o.occluders->find(c.id);
        if (!cube) return true;
        const core::Vec3i next =
            cube->cell + core::Vec3i{int(std::lround(n.x())), int(std::lround(n.y())), int(std::lround(n.z()))};
        const int id = o.occluders->idAt(next);
        return id == 0 || o.loose.contains(id);
    };
    std::vector<Label> labels;
    if (o.magnet_ids) {
        QFont f = p.font();
        f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
        p.setFont(f);
        for (const CubeInstance& c : scene.cubes) {
            if (!o.magnet_cubes.empty() && !o.magnet_cubes.contains(c.id)) continue;
            for (int m = 1; m <= 12; ++m) {
                // An edge shows when one of its two faces does.
                const QVector3D offset = magnetCentre(m);
                bool open = false;
                for (int k = 0; k < 3 && !open; ++k) {
                    if (offset[k] == 0) continue;
                    QVector3D n;
                    n[k] = offset[k] > 0 ? 1.0f : -1.0f;
                    open = faceOpen(c, n);
                }
                if (!open) continue;
                // The anchor just outside the magnet, on its own cube's side of a shared edge.
                const QVector3D at = c.model.map(offset * 1.1f);
                if (!visible(c, at)) continue;
                const QVector3D s = camera.project(at, size);
                if (s.z() < 0 || s.z() > 1) continue;
                const float pol = c.polarity[m - 1];
                const QString text = pol > 0   ? QStringLiteral("%1+").arg(m)
                                     : pol < 0 ? QStringLiteral("%1-").arg(m)
                                               : QString::number(m);
                const QColor back = pol > 0 ? QColor(180, 30, 25) : pol < 0 ? QColor(30, 70, 200) : QColor(60, 60, 60);
                labels.push_back({QPointF(s.x(), s.y()), text, back, (at - eye).length()});
            }
        }
        drawLabels(p, labels, drawn);
        labels.clear();
        p.setFont(QFont());
    }
    if (o.cube_ids) {
        for (const CubeInstance& c : scene.cubes) {
            // On the face most turned towards the eye that can be seen.
            std::optional<QVector3D> best;
            float bestFacing = 0;
            for (int k = 0; k < 6; ++k) {
                QVector3D n;
                n[k / 2] = k % 2 ? -1.0f : 1.0f;
                if (!faceOpen(c, n)) continue;
                const QVector3D at = c.model.map(n * 0.5f);
                const float facing = QVector3D::dotProduct(c.model.mapVector(n), (eye - at).normalized());
                if (facing <= bestFacing || !visible(c, c.model.map(n * 0.52f))) continue;
                best = at;
                bestFacing = facing;
            }
            if (!best) continue;
            const QVector3D s = camera.project(*best, size);
            if (s.z() < 0 || s.z() > 1) continue;
            labels.push_back(
                {QPointF(s.x(), s.y()), QString::number(c.id), QColor(20, 20, 20), (*best - eye).length()});
        }
        drawLabels(p, labels, drawn);
    }
    if (o.axis_gizmo) drawGizmo(p, camera, size);
    return drawn;
}

} // namespace evmc::app
