#include "evmc/render/camera.h"

#include <algorithm>
#include <cmath>

namespace evmc::app {

QVector3D Camera::eye() const
{
    const float yaw = qDegreesToRadians(yaw_deg), pitch = qDegreesToRadians(pitch_deg);
    const QVector3D dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return target + dir * distance;
}

QMatrix4x4 Camera::view() const
{
    QMatrix4x4 m;
    m.lookAt(eye(), target, QVector3D(0, 1, 0));
    return m;
}

QMatrix4x4 Camera::projection(const QSize& size) const
{
    QMatrix4x4 m;
    const float aspect = size.height() > 0 ? float(size.width()) / float(size.height()) : 1.0f;
    // Near and far follow the distance so large lattices keep depth precision.
    m.perspective(fovy_deg, aspect, std::max(0.05f, distance * 0.02f), distance * 20.0f + 200.0f);
    return m;
}

void Camera::orbit(float dYaw, float dPitch)
{
    yaw_deg = std::fmod(yaw_deg + dYaw, 360.0f);
    pitch_deg = std::clamp(pitch_deg + dPitch, -89.0f, 89.0f);
}

void Camera::pan(float dx, float dy, const QSize& size)
{
    const QMatrix4x4 v = view();
    const QVector3D right(v(0, 0), v(0, 1), v(0, 2));
    const QVector3D up(v(1, 0), v(1, 1), v(1, 2));
    // One pixel at the target's depth.
    const float perPixel =
        2.0f * distance * std::tan(qDegreesToRadians(fovy_deg) / 2) / static_cast<float>(std::max(1, size.height()));
    target += (-right * dx + up * dy) * perPixel;
}

void Camera::zoom(float steps) { distance = std::clamp(distance * std::pow(0.85f, steps), 1.0f, 5000.0f); }

void Camera::fit(const QVector3D& lo, const QVector3D& hi, float aspect)
{
    target = (lo + hi) / 2;
    const float radius = ((hi - lo) / 2 + QVector3D(0.5f, 0.5f, 0.5f)).length();
    // The narrower of the vertical and horizontal fields of view decides.
    const float halfV = qDegreesToRadians(fovy_deg) / 2;
    const float halfH = std::atan(std::tan(halfV) * std::max(0.05f, aspect));
    distance = std::max(2.0f, radius / std::sin(std::min(halfV, halfH)) * 1.05f);
}

Ray Camera::ray(const QPointF& p, const QSize& size) const
{
    const QMatrix4x4 inv = (projection(size) * view()).inverted();
    const float x = float(2.0 * p.x() / std::max(1, size.width()) - 1.0);
    const float y = float(1.0 - 2.0 * p.y() / std::max(1, size.height()));
    const QVector3D nearP = inv.map(QVector3D(x, y, -1));
    const QVector3D farP = inv.map(QVector3D(x, y, 1));
    return {nearP, (farP - nearP).normalized()};
}

QVector3D Camera::project(const QVector3D& w, const QSize& size) const
{
    const QVector3D ndc = (projection(size) * view()).map(w);
    return {(ndc.x() + 1) / 2 * static_cast<float>(size.width()), (1 - ndc.y()) / 2 * static_cast<float>(size.height()),
            (ndc.z() + 1) / 2};
}

} // namespace evmc::app
