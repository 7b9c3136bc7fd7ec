// The hot loop of the Ampere method. Built with -O3 -fno-math-errno -fopenmp-simd (see
// physics/CMakeLists.txt): no -ffast-math, so every pair term is computed in IEEE double exactly as
// written; only the order of the additions differs from the scalar loop (lane-wise partial sums).
#include "evmc/physics/ampere.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace evmc::physics {

namespace {

struct Partial {
    double x = 0, y = 0, z = 0;
};

// Source elements are visited in tiles that stay in L1 while every target element passes over
// them. The clones let one portable binary use AVX-512 or AVX2+FMA when the CPU has them.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
Partial
sumRange(const Elements& t, const Elements& s, std::size_t p_begin, std::size_t p_end)
{
    constexpr std::size_t kTile = 512;
    const double* __restrict sx = s.x.data();
    const double* __restrict sy = s.y.data();
    const double* __restrict sz = s.z.data();
    const double* __restrict sdx = s.dx.data();
    const double* __restrict sdy = s.dy.data();
    const double* __restrict sdz = s.dz.data();
    const std::size_t nq = s.size();
    double fx = 0, fy = 0, fz = 0;
    for (std::size_t q0 = 0; q0 < nq; q0 += kTile) {
        const std::size_t q1 = std::min(nq, q0 + kTile);
        for (std::size_t p = p_begin; p < p_end; ++p) {
            const double px = t.x[p], py = t.y[p], pz = t.z[p];
            const double lx = t.dx[p], ly = t.dy[p], lz = t.dz[p];
            double ax = 0, ay = 0, az = 0;
#pragma omp simd reduction(+ : ax, ay, az)
            for (std::size_t q = q0; q < q1; ++q) {
                const double rx = px - sx[q], ry = py - sy[q], rz = pz - sz[q];
                const double r2 = rx * rx + ry * ry + rz * rz;
                const double inv3 = 1.0 / (r2 * std::sqrt(r2));
                const double lp_r = lx * rx + ly * ry + lz * rz;              // dl_p . r
                const double lp_lq = lx * sdx[q] + ly * sdy[q] + lz * sdz[q]; // dl_p . dl_q
                // dl_p x (dl_q x r) = dl_q (dl_p . r) - r (dl_p . dl_q)
                ax += (sdx[q] * lp_r - rx * lp_lq) * inv3;
                ay += (sdy[q] * lp_r - ry * lp_lq) * inv3;
                az += (sdz[q] * lp_r - rz * lp_lq) * inv3;
            }
            fx += ax;
            fy += ay;
            fz += az;
        }
    }
    return {fx, fy, fz};
}

} // namespace

Vec3 ampereSum(const Elements& target, const Elements& source, int threads)
{
    const std::size_t np = target.size();
    if (np == 0 || source.size() == 0) return {};
    std::size_t n = threads > 0 ? std::size_t(threads) : std::max(1u, std::thread::hardware_concurrency());
    n = std::min(n, np);
    std::vector<Partial> partial(n);
    if (n == 1) {
        partial[0] = sumRange(target, source, 0, np);
    } else {
        std::vector<std::thread> pool;
        pool.reserve(n - 1);
        auto bounds = [&](std::size_t i) { return np * i / n; };
        for (std::size_t i = 1; i < n; ++i)
            pool.emplace_back([&, i] { partial[i] = sumRange(target, source, bounds(i), bounds(i + 1)); });
        partial[0] = sumRange(target, source, 0, bounds(1));
        for (auto& th : pool) th.join();
    }
    Vec3 total;
    for (const auto& p : partial) total += Vec3{p.x, p.y, p.z};
    return total;
}

} // namespace evmc::physics
