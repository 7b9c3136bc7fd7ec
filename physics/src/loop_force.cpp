#include "evmc/physics/loop_force.h"

#include <algorithm>
#include <cmath>

namespace evmc::physics {

EllipticKE ellipticKE(double k)
{
    // K = pi / (2 AGM(1, k')). E = K * MAGM(1, k'^2), Adlaj's modified AGM (Notices AMS 59(8),
    // 2012): every step adds positive terms, so E keeps full precision as k -> 1, where the
    // classical sum 1 - sum 2^(n-1) c_n^2 cancels.
    const double kp2 = (1 - k) * (1 + k);
    const double kp = std::sqrt(kp2);
    // Both means in one loop: two independent chains of square roots overlap in the pipeline.
    double a = 1, b = kp;
    double x = 1, y = kp2, z = 0;
    for (int i = 0; i < 12 && (std::fabs(a - b) > 1e-15 * a || std::fabs(x - y) > 1e-15 * x); ++i) {
        const double an = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = an;
        const double root = std::sqrt((x - z) * (y - z));
        const double xn = 0.5 * (x + y);
        y = z + root;
        z = z - root;
        x = xn;
    }
    EllipticKE r;
    r.K = kPi / (2 * a);
    r.E = r.K * 0.5 * (x + y);
    return r;
}

FieldRZ loopField(double a, double current, double rho, double z)
{
    const double c = kMu0 * current / (2 * kPi);
    const double q = (a + rho) * (a + rho) + z * z;
    const double d = (a - rho) * (a - rho) + z * z;
    FieldRZ f;
    if (rho < 1e-9 * a) {
        // On the axis the rho-terms cancel; the limit is the textbook on-axis field.
        f.b_z = kMu0 * current * a * a / (2 * std::pow(a * a + z * z, 1.5));
        return f;
    }
    const double k = std::sqrt(4 * a * rho / q);
    const EllipticKE ke = ellipticKE(std::min(k, 1 - 1e-16));
    const double sq = std::sqrt(q);
    f.b_z = c / sq * (ke.K + (a * a - rho * rho - z * z) / d * ke.E);
    f.b_rho = c * z / (rho * sq) * (-ke.K + (a * a + rho * rho + z * z) / d * ke.E);
    return f;
}

Vec3 loopField(const Loop& loop, const Vec3& point)
{
    const Vec3 rel = point - loop.center;
    const double z = dot(rel, loop.normal);
    const Vec3 radial = rel - loop.normal * z;
    const double rho = norm(radial);
    const FieldRZ f = loopField(loop.radius_m, loop.current_A, rho, z);
    Vec3 b = loop.normal * f.b_z;
    if (rho > 0) b += radial * (f.b_rho / rho);
    return b;
}

Vec3 coaxialLoopForce(double a, double b, double z, double i1, double i2)
{
    // dl2 = b dphi phi_hat; phi_hat x rho_hat = -z_hat; phi_hat x z_hat = rho_hat integrates to 0.
    return {0, 0, -2 * kPi * b * i2 * loopField(a, i1, b, z).b_rho};
}

Vec3 loopPairForce(const Loop& src, const Loop& tgt, double rel_tol)
{
    const Vec3 rel = tgt.center - src.center;
    const double axial = dot(rel, src.normal);
    const double lateral = norm(rel - src.normal * axial);
    if (lateral < 1e-12 * std::max(src.radius_m, tgt.radius_m) &&
        std::fabs(std::fabs(dot(src.normal, tgt.normal)) - 1) < 1e-15) {
        const double sign = dot(src.normal, tgt.normal) > 0 ? 1.0 : -1.0;
        return src.normal * coaxialLoopForce(src.radius_m, tgt.radius_m, axial, src.current_A, sign * tgt.current_A).z;
    }
    // Parallel planes (the presets): the plane through the source axis and the target centre is
    // a mirror of the whole arrangement, so the points at phi and -phi give mirror-image forces.
    // Measuring phi from that plane, the half circle [0, pi] suffices: F = sum of dF + R dF,
    // R flipping the component normal to the mirror. The result is the full-circle trapezoid.
    const Vec3 lateral_vec = rel - src.normal * axial;
    const bool mirror = std::fabs(std::fabs(dot(src.normal, tgt.normal)) - 1) < 1e-15 && lateral > 0;
    const Vec3 u = mirror ? lateral_vec / lateral : anyPerpendicular(tgt.normal), v = cross(tgt.normal, u);
    auto integrand = [&](double phi) {
        const double c = std::cos(phi), s = std::sin(phi);
        const Vec3 point = tgt.center + (u * c + v * s) * tgt.radius_m;
        const Vec3 tangent = (v * c - u * s) * tgt.radius_m; // d(point)/dphi
        return cross(tangent, loopField(src, point));
    };
    auto pair = [&](double phi) { // dF(phi) + dF(-phi)
        const Vec3 f = integrand(phi);
        return (f - v * dot(f, v)) * 2.0;
    };
    // Trapezoid on n points; doubling reuses the previous points (the midpoints are new).
    int n = 16;
    Vec3 sum;
    if (mirror) {
        sum = integrand(0) + integrand(kPi);
        for (int i = 1; i < n / 2; ++i) sum += pair(2 * kPi * i / n);
    } else {
        for (int i = 0; i < n; ++i) sum += integrand(2 * kPi * i / n);
    }
    Vec3 estimate = sum * (2 * kPi / n * tgt.current_A);
    for (int level = 0; level < 16; ++level) {
        if (mirror)
            for (int i = 0; i < n / 2; ++i) sum += pair(2 * kPi * (i + 0.5) / n);
        else
            for (int i = 0; i < n; ++i) sum += integrand(2 * kPi * (i + 0.5) / n);
        n *= 2;
        const Vec3 next = sum * (2 * kPi / n * tgt.current_A);
        const double scale = norm(next);
        const double change = norm(next - estimate);
        estimate = next;
        if (change <= rel_tol * scale || scale == 0) break;
    }
    return estimate;
}

} // namespace evmc::physics
