// An orbit camera around a target point; y is up (as in the paper's shapes). Lengths are in cube
// edges (one lattice cell = 1).
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>
#include <QVector3D>

namespace evmc::app {

struct Ray {
    QVector3D origin, direction; // direction normalized
};

class Camera {
public:
    QMatrix4x4 view() const;
    QMatrix4x4 projection(const QSize& size) const;
    QVector3D eye() const;

    void orbit(float dYaw_deg, float dPitch_deg);
    // Moves the target by a screen-space drag of (dx, dy) pixels in a view of `size`.
    void pan(float dx_px, float dy_px, const QSize& size);
    void zoom(float steps); // positive: closer
    // Frames the box [lo, hi] (cell centres; cubes extend 0.5 beyond) in a view of width/height
    // `aspect`.
    void fit(const QVector3D& lo, const QVector3D& hi, float aspect = 4.0f / 3.0f);

    // The ray through pixel `p` (logical pixels, origin top left) of a view of `size`.
    Ray ray(const QPointF& p, const QSize& size) const;
    // Where world point `w` lands in a view of `size` (logical pixels); z of the result < 0 or > 1
    // means it is outside the depth range.
    QVector3D project(const QVector3D& w, const QSize& size) const;

    QVector3D target{0, 0, 0};
    float yaw_deg = 35.0f;   // about +y, from +z towards +x
    float pitch_deg = 30.0f; // above the horizon
    float distance = 8.0f;
    float fovy_deg = 40.0f;
};

} // namespace evmc::app
