#include "evmc/model/maneuver_animation.h"

#include <algorithm>
#include <cmath>

namespace evmc::app {

namespace {

// How far the turn has got at the end of Launch, Travel and Catch: the launching pulse starts the
// swing, Travel carries most of it, Catch pulls the cube home.
constexpr double kTurnAtPhaseEnd[3] = {0.08, 0.92, 1.0};

QVector3D vec(const core::Vec3i& v) { return QVector3D(float(v.x), float(v.y), float(v.z)); }

} // namespace

ManeuverAnimation::ManeuverAnimation(const core::ResolvedManeuver& m, const core::MagnetPlan& plan) : m_(m), plan_(plan)
{
    hinge_ = vec(m.hinge_centre2) / 2.0f;
    const QVector3D axis = vec(core::unit(m.request.axis));
    const float degrees = float(core::kindDegrees(m.kind));
    // The turn's sense is whichever carries the start cell's centre onto the end cell's.
    float sign = 1.0f;
    const QVector3D from = vec(m.from), to = vec(m.to);
    const QVector3D plus = QQuaternion::fromAxisAndAngle(axis, degrees).rotatedVector(from - hinge_) + hinge_;
    const QVector3D minus = QQuaternion::fromAxisAndAngle(axis, -degrees).rotatedVector(from - hinge_) + hinge_;
    if ((minus - to).lengthSquared() < (plus - to).lengthSquared()) sign = -1.0f;
    keys_[0] = QQuaternion();
    for (int k = 0; k < 3; ++k)
        keys_[k + 1] = QQuaternion::fromAxisAndAngle(axis, sign * degrees * float(kTurnAtPhaseEnd[k]));
}

int ManeuverAnimation::phaseAt(double t) const
{
    double end = 0;
    for (int k = 0; k < 3; ++k) {
        end += plan_.phases[k].duration_s;
        if (t < end) return k;
    }
    return 3;
}

double ManeuverAnimation::turnFractionAt(double t) const
{
    double start = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = plan_.phases[k].duration_s;
        if (t < start + d) {
            double f = d > 0 ? (t - start) / d : 1.0;
            f = f * f * (3 - 2 * f); // ease in and out within a phase
            const double a = k == 0 ? 0.0 : kTurnAtPhaseEnd[k - 1];
            return a + (kTurnAtPhaseEnd[k] - a) * std::clamp(f, 0.0, 1.0);
        }
        start += d;
    }
    return 1.0;
}

QMatrix4x4 ManeuverAnimation::transformAt(double t) const
{
    // Slerp between the key orientations of the phase boundaries (each less than 180 degrees
    // apart, so the path is unique).
    double start = 0;
    QQuaternion q = keys_[3];
    for (int k = 0; k < 3; ++k) {
        const double d = plan_.phases[k].duration_s;
        if (t < start + d) {
            const double a = k == 0 ? 0.0 : kTurnAtPhaseEnd[k - 1];
            const double f = (turnFractionAt(t) - a) / (kTurnAtPhaseEnd[k] - a);
            q = QQuaternion::slerp(keys_[k], keys_[k + 1], float(std::clamp(f, 0.0, 1.0)));
            break;
        }
        start += d;
    }
    if (t < 0) q = keys_[0];
    QMatrix4x4 m;
    m.translate(hinge_);
    m.rotate(q);
    m.translate(-hinge_);
    return m;
}

Polarities ManeuverAnimation::polaritiesAt(double t) const
{
    Polarities out;
    const int phase = phaseAt(t);
    if (t < 0 || phase > 2) return out; // before the start or after the release: all off
    for (int k = 0; k <= phase; ++k)
        for (const auto& a : plan_.phases[k].assignments) {
            if (a.magnet_id < 1 || a.magnet_id > 12) continue;
            auto& arr = out[a.cube_id];
            arr[a.magnet_id - 1] = a.polarity;
        }
    return out;
}

} // namespace evmc::app
