// The paper's Ampere sum for coils whose elements repeat (ampere.h, ampereSumPeriodic).
//
// Target run t (Nt elements, period P, shift tau) and source run s (Ns elements, period P, shift
// sigma tau, sigma = +1 or -1). Write i = I P + a and j = J P + b (0 <= a, b < P). The pair term
// depends on t_i - s_j and the two dl: moving both by a period leaves it unchanged when
// (I, J) -> (I + 1, J + sigma), so it depends only on (a, b, K) with K = I - J for sigma = +1 and
// K = I + J for sigma = -1: r = t_a - s_b + K tau. With It(a) = #{I : I P + a < Nt} and Js(b)
// likewise, class (a, b, K) stands for
//   sigma = +1: w = min(It(a), Js(b) + K) - max(0, K),   K from 1 - Js(b) to It(a) - 1
//   sigma = -1: w = min(K, It(a) - 1) - max(0, K - Js(b) + 1) + 1,   K from 0 to It(a) + Js(b) - 2
// pairs (they add up to Nt Ns): P (Nt + Ns) terms instead of Nt Ns, 160,000 instead of 64 M for the
// paper's D = 8,000 at 10 elements per turn. residueClasses sums them (only 1 / |r|^3 changes with
// K; the vector is put together once per (a, b)). Side by side, a half-turn symmetry of the pair
// halves the classes again (halfTurnAxis below; those lines are summed on real element pairs by
// fixedTarget). Same flags as the direct kernel (physics/CMakeLists.txt): no -ffast-math.
#include "evmc/physics/ampere.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace evmc::physics {

namespace {

struct Sum3 {
    double x = 0, y = 0, z = 0;
    void add(const Sum3& o)
    {
        x += o.x;
        y += o.y;
        z += o.z;
    }
};

// sum over source q in [q0, q1) of w[q - q0] * dl_p x (dl_q x r) / |r|^3 for one target element p.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
Sum3 fixedTarget(const Elements& t, std::size_t p, const Elements& s, std::size_t q0, std::size_t q1, const double* __restrict w,
                 const Vec3& shift)
{
    const double* __restrict sx = s.x.data() + q0;
    const double* __restrict sy = s.y.data() + q0;
    const double* __restrict sz = s.z.data() + q0;
    const double* __restrict sdx = s.dx.data() + q0;
    const double* __restrict sdy = s.dy.data() + q0;
    const double* __restrict sdz = s.dz.data() + q0;
    const double px = t.x[p] + shift.x, py = t.y[p] + shift.y, pz = t.z[p] + shift.z;
    const double lx = t.dx[p], ly = t.dy[p], lz = t.dz[p];
    const std::size_t n = q1 - q0;
    double ax = 0, ay = 0, az = 0;
#pragma omp simd reduction(+ : ax, ay, az)
    for (std::size_t q = 0; q < n; ++q) {
        const double rx = px - sx[q], ry = py - sy[q], rz = pz - sz[q];
        const double r2 = rx * rx + ry * ry + rz * rz;
        const double inv3 = w[q] / (r2 * std::sqrt(r2));
        const double lp_r = lx * rx + ly * ry + lz * rz;
        const double lp_lq = lx * sdx[q] + ly * sdy[q] + lz * sdz[q];
        ax += (sdx[q] * lp_r - rx * lp_lq) * inv3;
        ay += (sdy[q] * lp_r - ry * lp_lq) * inv3;
        az += (sdz[q] * lp_r - rz * lp_lq) * inv3;
    }
    return {ax, ay, az};
}

// The classes of one target residue a (element t_a, dl_a) against every source residue b of the
// first period (elements s_b, dl_b, nb of them), at every period offset K: the pair moved by K
// periods is r_K = r_0 + K tau with r_0 = t_a - s_b. With z_0 and rho the parts of r_0 along and
// across tau, |r_K|^2 = rho^2 + (z_0 + K |tau|)^2, and with both dl fixed only two scalar sums per b remain,
// S0 = sum w_K / |r_K|^3 and S1 = sum K w_K / |r_K|^3:
//   sum_K w_K dl_a x (dl_b x r_K) / |r_K|^3 = dl_b ((dl_a . r_0) S0 + (dl_a . tau) S1) - (r_0 S0 + tau S1) (dl_a . dl_b).
// The residues b sit in SIMD lanes (structure of arrays, no branches: the weights are clamped to 0
// outside a residue's range of K), K runs in the outer loop. Weights: equal shifts (sign +1),
// K = I - J, w = min(It, Js + K) - max(0, K); opposite shifts, K = I + J,
// w = min(K, It - 1) - max(0, K - Js + 1) + 1.
std::atomic<bool>& avx512Allowed()
{
    static std::atomic<bool> allowed{true};
    return allowed;
}

// The loop over K of residueClasses, the residues b in SIMD lanes: s0[b] += w / |r|^3 and
// s1[b] += K w / |r|^3. Portable version: every term IEEE double as written.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
void classLoopExact(const double* __restrict z0, const double* __restrict rho2, const double* __restrict js,
                    double* __restrict s0, double* __restrict s1, std::size_t nb, long k0, long k1, double it,
                    double tau_m, int sign)
{
    for (long k = k0; k <= k1; ++k) {
        const double K = double(k), kz = K * tau_m;
        // w = max(0, top_b - bottom_b): sign +1: top = min(It, Js + K), bottom = max(0, K);
        // sign -1: top = min(K, It - 1) + 1, bottom = max(0, K - Js + 1).
        const double fixed_top = std::min(K, it - 1) + 1, fixed_bottom = std::max(0.0, K);
#pragma omp simd
        for (std::size_t b = 0; b < nb; ++b) {
            const double z = z0[b] + kz;
            const double r2 = z * z + rho2[b];
            const double top = sign > 0 ? std::min(it, js[b] + K) : fixed_top;
            const double bottom = sign > 0 ? fixed_bottom : std::max(0.0, K - js[b] + 1);
            const double inv3 = std::max(0.0, top - bottom) / (r2 * std::sqrt(r2));
            s0[b] += inv3;
            s1[b] += K * inv3;
        }
    }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define EVMC_AMPERE_AVX512 1
// GCC 12's own AVX-512 intrinsics (their _mm512_undefined_pd) trip -Wmaybe-uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The same with AVX-512, where the square root and the division (not the multiplies) bound the loop:
// y = 1 / sqrt(r2) from the hardware's estimate (relative error below 2^-14 by the ISA), then
// 1 / r^3 = y^3 (1 - e)^(-3/2) with e = 1 - r2 y^2, the series to e^4 (the next term, 2.7 e^5, is
// below 1e-19): a few units in the last place, as the tests against the long-double sum check.
// Lanes past nb read rho2 = 1 and js = 0, so their weight is 0. Only called when the CPU has AVX-512F.
// w / |r|^3 for 8 residues at one K (classLoop512).
__attribute__((target("avx512f,fma"), always_inline)) inline __m512d classTerm512(__m512d Z0, __m512d R, __m512d J,
                                                                                  __m512d KK, __m512d TAU, __m512d IT,
                                                                                  __m512d bottom, __m512d top, int sign)
{
    const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
    const __m512d z = _mm512_fmadd_pd(KK, TAU, Z0);
    const __m512d r2 = _mm512_fmadd_pd(z, z, R);
    const __m512d w =
        sign > 0
            ? _mm512_max_pd(zero, _mm512_sub_pd(_mm512_min_pd(IT, _mm512_add_pd(J, KK)), bottom))
            : _mm512_max_pd(zero, _mm512_sub_pd(top, _mm512_max_pd(zero, _mm512_add_pd(_mm512_sub_pd(KK, J), one))));
    const __m512d y = _mm512_rsqrt14_pd(r2);
    const __m512d yy = _mm512_mul_pd(y, y);
    const __m512d e = _mm512_fnmadd_pd(r2, yy, one);
    __m512d p = _mm512_fmadd_pd(e, _mm512_set1_pd(2.4609375), _mm512_set1_pd(2.1875));
    p = _mm512_fmadd_pd(p, e, _mm512_set1_pd(1.875));
    p = _mm512_fmadd_pd(p, e, _mm512_set1_pd(1.5));
    p = _mm512_mul_pd(p, e);
    const __m512d y3w = _mm512_mul_pd(_mm512_mul_pd(yy, y), w);
    return _mm512_fmadd_pd(y3w, p, y3w);
}

__attribute__((target("avx512f,fma"))) void classLoop512(const double* z0, const double* rho2, const double* js,
                                                         double* s0, double* s1, std::size_t nb, long k0, long k1,
                                                         double it, double tau_m, int sign)
{
    const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0), IT = _mm512_set1_pd(it),
                  TAU = _mm512_set1_pd(tau_m);
    auto mask = [&](std::size_t b) {
        return b >= nb ? __mmask8(0) : nb - b >= 8 ? __mmask8(0xFF) : __mmask8((1u << (nb - b)) - 1);
    };
    // Two groups of 8 residues per pass share the per-K work and give the core two independent chains.
    for (std::size_t b = 0; b < nb; b += 16) {
        const __mmask8 m0 = mask(b), m1 = mask(b + 8);
        const __m512d Z0a = _mm512_maskz_loadu_pd(m0, z0 + b), Ra = _mm512_mask_loadu_pd(one, m0, rho2 + b),
                      Ja = _mm512_maskz_loadu_pd(m0, js + b);
        const __m512d Z0b = _mm512_maskz_loadu_pd(m1, z0 + b + 8), Rb = _mm512_mask_loadu_pd(one, m1, rho2 + b + 8),
                      Jb = _mm512_maskz_loadu_pd(m1, js + b + 8);
        __m512d Aa = zero, Ba = zero, Ab = zero, Bb = zero;
        for (long k = k0; k <= k1; ++k) {
            const double K = double(k);
            const __m512d KK = _mm512_set1_pd(K), bottom = _mm512_set1_pd(std::max(0.0, K)),
                          top = _mm512_set1_pd(std::min(K, it - 1) + 1);
            const __m512d ia = classTerm512(Z0a, Ra, Ja, KK, TAU, IT, bottom, top, sign),
                          ib = classTerm512(Z0b, Rb, Jb, KK, TAU, IT, bottom, top, sign);
            Aa = _mm512_add_pd(Aa, ia);
            Ba = _mm512_fmadd_pd(KK, ia, Ba);
            Ab = _mm512_add_pd(Ab, ib);
            Bb = _mm512_fmadd_pd(KK, ib, Bb);
        }
        _mm512_mask_storeu_pd(s0 + b, m0, Aa);
        _mm512_mask_storeu_pd(s1 + b, m0, Ba);
        if (m1) {
            _mm512_mask_storeu_pd(s0 + b + 8, m1, Ab);
            _mm512_mask_storeu_pd(s1 + b + 8, m1, Bb);
        }
    }
}
#pragma GCC diagnostic pop
#endif

void classLoop(const double* z0, const double* rho2, const double* js, double* s0, double* s1, std::size_t nb, long k0,
               long k1, double it, double tau_m, int sign)
{
#ifdef EVMC_AMPERE_AVX512
    static const bool avx512 = __builtin_cpu_supports("avx512f");
    if (avx512 && avx512Allowed().load(std::memory_order_relaxed))
        return classLoop512(z0, rho2, js, s0, s1, nb, k0, k1, it, tau_m, sign);
#endif
    classLoopExact(z0, rho2, js, s0, s1, nb, k0, k1, it, tau_m, sign);
}

struct Scratch {
    std::vector<double> z0, rho2, s0, s1;
};

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
Sum3 residueClasses(const Vec3& ta, const Vec3& la, const Elements& s, std::size_t b0, std::size_t nb,
                    const double* __restrict js, double it, int sign, const Vec3& tau, Scratch& scratch)
{
    const double* __restrict sx = s.x.data() + b0;
    const double* __restrict sy = s.y.data() + b0;
    const double* __restrict sz = s.z.data() + b0;
    const double* __restrict sdx = s.dx.data() + b0;
    const double* __restrict sdy = s.dy.data() + b0;
    const double* __restrict sdz = s.dz.data() + b0;
    for (auto* v : {&scratch.z0, &scratch.rho2, &scratch.s0, &scratch.s1}) v->assign(nb, 0.0);
    double* __restrict z0 = scratch.z0.data();
    double* __restrict rho2 = scratch.rho2.data();
    double* __restrict s0 = scratch.s0.data();
    double* __restrict s1 = scratch.s1.data();
    const double tau_m = norm(tau);
    const double ux = tau.x / tau_m, uy = tau.y / tau_m, uz = tau.z / tau_m;
    double js_max = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        const double rx = ta.x - sx[b], ry = ta.y - sy[b], rz = ta.z - sz[b];
        const double z = rx * ux + ry * uy + rz * uz;
        const double ax = rx - ux * z, ay = ry - uy * z, az = rz - uz * z;
        z0[b] = z;
        rho2[b] = ax * ax + ay * ay + az * az;
        js_max = std::max(js_max, js[b]);
    }
    const long k0 = sign > 0 ? 1 - long(js_max) : 0, k1 = sign > 0 ? long(it) - 1 : long(it) + long(js_max) - 2;
    classLoop(z0, rho2, js, s0, s1, nb, k0, k1, it, tau_m, sign);
    const double la_tau = la.x * tau.x + la.y * tau.y + la.z * tau.z;
    double fx = 0, fy = 0, fz = 0;
#pragma omp simd reduction(+ : fx, fy, fz)
    for (std::size_t b = 0; b < nb; ++b) {
        const double rx = ta.x - sx[b], ry = ta.y - sy[b], rz = ta.z - sz[b];
        const double along = (la.x * rx + la.y * ry + la.z * rz) * s0[b] + la_tau * s1[b];
        const double la_lb = la.x * sdx[b] + la.y * sdy[b] + la.z * sdz[b];
        fx += sdx[b] * along - (rx * s0[b] + tau.x * s1[b]) * la_lb;
        fy += sdy[b] * along - (ry * s0[b] + tau.y * s1[b]) * la_lb;
        fz += sdz[b] * along - (rz * s0[b] + tau.z * s1[b]) * la_lb;
    }
    return {fx, fy, fz};
}

// How the shifts of two runs relate: +1 equal, -1 opposite, 0 neither (no common period).
int shiftSign(const ElementRun& t, const ElementRun& s)
{
    const double scale = std::max(norm(t.shift_m), norm(s.shift_m));
    if (!(scale > 0) || t.period != s.period || t.period == 0) return 0;
    if (norm(t.shift_m - s.shift_m) <= 1e-12 * scale) return 1;
    if (norm(t.shift_m + s.shift_m) <= 1e-12 * scale) return -1;
    return 0;
}

// One line of work: a target element against a weighted source range (the half-turn's lines), or
// the classes of one target residue against every source residue (residueClasses).
struct Line {
    bool classes = false;
    std::size_t fixed = 0, begin = 0, end = 0; // fixed target element, source range
    const double* weights = nullptr;           // half-turn lines: one per source element
    bool mirrored = false;                     // stands also for its classes' images under the half-turn (below)
    // classes: `fixed` is residue a's element, [begin, end) the source's first period, js their
    // period counts Js(b), it = It(a), sign the runs' shifts' relation, tau the target run's shift.
    const double* js = nullptr;
    double it = 0;
    int sign = 1;
    Vec3 tau;
    std::size_t class_terms = 0;
    std::size_t terms() const { return classes ? class_terms : end - begin; }
};

std::size_t blocks(std::size_t count, std::size_t period, std::size_t residue)
{
    return residue < count ? (count - residue + period - 1) / period : 0;
}

struct Store {
    std::vector<std::unique_ptr<std::vector<double>>> weights;
};

void addRunPair(const ElementRun& tr, const ElementRun& sr, int sign, bool mirrored, std::vector<Line>& lines,
                Store& store)
{
    const std::size_t P = tr.period, Nt = tr.count, Ns = sr.count;
    std::vector<std::size_t> It(P), Js(P);
    for (std::size_t r = 0; r < P; ++r) {
        It[r] = blocks(Nt, P, r);
        Js[r] = blocks(Ns, P, r);
    }
    if (!mirrored) {
        const std::size_t nb = std::min(P, Ns);
        auto& js = *store.weights.emplace_back(std::make_unique<std::vector<double>>(nb));
        std::size_t js_max = 0;
        for (std::size_t b = 0; b < nb; ++b) {
            js[b] = double(Js[b]);
            js_max = std::max(js_max, Js[b]);
        }
        for (std::size_t a = 0; a < std::min(P, Nt); ++a) {
            Line l;
            l.classes = true;
            l.fixed = tr.begin + a;
            l.begin = sr.begin;
            l.end = sr.begin + nb;
            l.js = js.data();
            l.it = double(It[a]);
            l.sign = sign;
            l.tau = tr.shift_m;
            l.class_terms = nb * (It[a] + js_max - 1);
            lines.push_back(l);
        }
        return;
    }
    // The target's first period (i = a) against the source from j = a on covers the classes with
    // d = i - j <= 0, each on a real pair with weight min(It(a), Js(b) - J); the half-turn takes
    // those with d < 0 (j > a) onto those with d > 0 (every other class) with the same weight. Weights are
    // filled period by period (J, b) rather than by dividing every index: the division would cost
    // as much as the pair terms.
    std::map<std::size_t, const double*> partA;
    auto weightsA = [&](std::size_t it) {
        auto [pos, fresh] = partA.emplace(it, nullptr);
        if (fresh) {
            auto& w = *store.weights.emplace_back(std::make_unique<std::vector<double>>(Ns));
            std::size_t j = 0;
            for (std::size_t J = 0; j < Ns; ++J)
                for (std::size_t b = 0; b < P && j < Ns; ++b, ++j) w[j] = double(std::min(it, Js[b] - J));
            pos->second = w.data();
        }
        return pos->second;
    };
    auto line = [&](std::size_t fixed, std::size_t begin, std::size_t end, const double* weights, bool images) {
        Line l;
        l.fixed = fixed;
        l.begin = begin;
        l.end = end;
        l.weights = weights;
        l.mirrored = images;
        lines.push_back(l);
    };
    for (std::size_t a = 0; a < std::min(P, Nt); ++a)
        if (a + 1 < Ns) line(tr.begin + a, sr.begin + a + 1, sr.begin + Ns, weightsA(It[a]) + a + 1, true);
    for (std::size_t a = 0; a < std::min({P, Nt, Ns}); ++a)
        line(tr.begin + a, sr.begin + a, sr.begin + a + 1, weightsA(It[a]) + a, false);
}

// The side-by-side pair of identical helices is symmetric under a half-turn Q about the line through
// both coils' centres: it takes element k of every run of either coil to element count - 1 - k of
// the same run, with dl reversed. The pair term is bilinear in the two dl and depends on r only
// through rotations, so term(sigma(i), sigma(j)) = Q term(i, j), and a class and its image add up
// to (1 + Q) v = 2 u (u . v). Returns the axis u when both coils map onto themselves so, to
// rounding: the discretization's angles of up to thousands of radians leave about 1e-14 relative in
// the positions and 3e-13 in dl (measured at D = 1,200; at D = 8,000 and 800 turns the check
// passes, see physics_bench's half_turn); an asymmetric pair misses by order 1. The tolerances
// (1e-11, 1e-10) sit between.
std::optional<Vec3> halfTurnAxis(const Discretization& t, const Vec3& shift, const Discretization& s)
{
    if (t.runs.empty() || s.runs.empty()) return std::nullopt;
    // Q fixes the midpoint of an element and its image: the ends of the first run of each coil give
    // two points of the axis (the check below decides whether it is one).
    auto middle = [](const Discretization& d, const Vec3& move) {
        const Elements& e = d.elements;
        const std::size_t i = d.runs[0].begin, m = i + d.runs[0].count - 1;
        return Vec3{e.x[i] + e.x[m], e.y[i] + e.y[m], e.z[i] + e.z[m]} * 0.5 + move;
    };
    const Vec3 cs = middle(s, {}), ct = middle(t, shift);
    const double apart = norm(ct - cs);
    if (!(apart > 0)) return std::nullopt;
    const Vec3 u = (ct - cs) / apart;
    // Q is an involution, so half of each run is checked; the first element off ends the check.
    auto maps = [&](const Discretization& d, const Vec3& move) {
        const Elements& e = d.elements;
        for (const ElementRun& run : d.runs)
            for (std::size_t k = 0; 2 * k < run.count; ++k) {
                const std::size_t i = run.begin + k, m = run.begin + run.count - 1 - k;
                const Vec3 v = Vec3{e.x[i], e.y[i], e.z[i]} + move - cs, l{e.dx[i], e.dy[i], e.dz[i]};
                const Vec3 ep = u * (2 * dot(u, v)) - v - (Vec3{e.x[m], e.y[m], e.z[m]} + move - cs);
                const Vec3 ed = u * (2 * dot(u, l)) - l + Vec3{e.dx[m], e.dy[m], e.dz[m]};
                if (!(dot(ep, ep) <= 1e-22 * dot(v, v) && dot(ed, ed) <= 1e-20 * dot(l, l))) return false;
            }
        return true;
    };
    if (!maps(s, {}) || !maps(t, shift)) return std::nullopt;
    return u;
}

// Whether a pair of runs takes the half-turn's shortcut: equal lengths and equal shifts.
bool mirrors(const PeriodicPlan& plan, const ElementRun& tr, const ElementRun& sr)
{
    return plan.half_turn_axis && shiftSign(tr, sr) > 0 && tr.count == sr.count;
}

// The terms addRunPair's lines hold.
std::size_t lineTerms(const ElementRun& tr, const ElementRun& sr, bool mirrored)
{
    const std::size_t P = tr.period, Nt = tr.count, Ns = sr.count;
    if (!mirrored) return std::min(P, Nt) * Ns + (Nt > P ? std::min(P, Ns) * (Nt - P) : 0);
    std::size_t terms = 0;
    for (std::size_t a = 0; a < std::min(P, Nt); ++a) terms += Ns - std::min(Ns, a);
    return terms;
}

} // namespace

bool ampereAllowAvx512(bool allowed) { return avx512Allowed().exchange(allowed); }

PeriodicPlan planPeriodic(const Discretization& target, const Discretization& source, const Vec3& target_shift_m)
{
    PeriodicPlan plan;
    double direct = 0;
    for (const ElementRun& tr : target.runs) {
        for (const ElementRun& sr : source.runs) {
            direct += double(tr.count) * double(sr.count);
            const int sign = shiftSign(tr, sr);
            if (sign == 0) return {};
            plan.terms += double(tr.period) * double(tr.count + sr.count);
        }
    }
    std::size_t covered_t = 0, covered_s = 0;
    for (const ElementRun& r : target.runs) covered_t += r.count;
    for (const ElementRun& r : source.runs) covered_s += r.count;
    if (target.runs.empty() || source.runs.empty() || covered_t != target.elements.size() ||
        covered_s != source.elements.size())
        return {};
    // The half-turn is looked for even where the classes would not pay (a period as long as the run:
    // D and the turns without a common factor, or one turn), since it still halves the pairs there.
    plan.half_turn_axis = halfTurnAxis(target, target_shift_m, source);
    if (plan.half_turn_axis) {
        plan.terms = 0;
        for (const ElementRun& tr : target.runs)
            for (const ElementRun& sr : source.runs) plan.terms += double(lineTerms(tr, sr, mirrors(plan, tr, sr)));
    }
    plan.usable = plan.terms < direct;
    if (!plan.usable) plan.half_turn_axis.reset();
    return plan;
}

Vec3 ampereSumPeriodic(const Discretization& target, const Discretization& source, int threads,
                       const Vec3& target_shift_m)
{
    const PeriodicPlan plan = planPeriodic(target, source, target_shift_m);
    // A screw term (one pair, its turned copies summed, and the check that the coils are such a
    // pair) costs about 40 periodic terms: P (Nt + Ns) against 40 (Nt + Ns).
    const double screw_terms = 40.0 * double(target.elements.size() + source.elements.size());
    if (!plan.usable || plan.terms > screw_terms)
        if (const auto screw = ampereSumScrew(target, source, target_shift_m)) return *screw;
    if (!plan.usable) {
        if (target_shift_m == Vec3{}) return ampereSum(target.elements, source.elements, threads);
        Elements moved = target.elements;
        for (std::size_t i = 0; i < moved.size(); ++i) {
            moved.x[i] += target_shift_m.x;
            moved.y[i] += target_shift_m.y;
            moved.z[i] += target_shift_m.z;
        }
        return ampereSum(moved, source.elements, threads);
    }
    std::vector<Line> lines;
    Store store;
    for (const ElementRun& tr : target.runs)
        for (const ElementRun& sr : source.runs)
            addRunPair(tr, sr, shiftSign(tr, sr), mirrors(plan, tr, sr), lines, store);

    struct Totals {
        Sum3 plain, mirrored;
    };
    const Elements& te = target.elements;
    const Elements& se = source.elements;
    auto work = [&](std::size_t k0, std::size_t k1) {
        Totals total;
        Scratch scratch;
        for (std::size_t k = k0; k < k1; ++k) {
            const Line& l = lines[k];
            if (!l.classes) {
                (l.mirrored ? total.mirrored : total.plain)
                    .add(fixedTarget(te, l.fixed, se, l.begin, l.end, l.weights, target_shift_m));
                continue;
            }
            total.plain.add(residueClasses(Vec3{te.x[l.fixed], te.y[l.fixed], te.z[l.fixed]} + target_shift_m,
                                           Vec3{te.dx[l.fixed], te.dy[l.fixed], te.dz[l.fixed]}, se, l.begin,
                                           l.end - l.begin, l.js, l.it, l.sign, l.tau, scratch));
        }
        return total;
    };
    std::vector<double> terms_before(lines.size() + 1, 0.0);
    for (std::size_t k = 0; k < lines.size(); ++k) terms_before[k + 1] = terms_before[k] + double(lines[k].terms());
    const double terms = terms_before.back();
    std::size_t n = threads > 0 ? std::size_t(threads) : std::max(1u, std::thread::hardware_concurrency());
    // Starting a thread costs about as much as 100,000 terms: small sums stay on one.
    n = std::max<std::size_t>(1, std::min({n, lines.size(), std::size_t(1 + terms / 300000)}));
    std::vector<Totals> partial(n);
    // Equal shares of the terms (the lines differ in length).
    auto bounds = [&](std::size_t i) {
        return std::size_t(std::lower_bound(terms_before.begin(), terms_before.end(), terms * double(i) / double(n)) -
                           terms_before.begin());
    };
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < n; ++i) pool.emplace_back([&, i] { partial[i] = work(bounds(i), bounds(i + 1)); });
    partial[0] = work(0, bounds(1));
    for (auto& th : pool) th.join();
    Sum3 plain, mirrored;
    for (const Totals& p : partial) {
        plain.add(p.plain);
        mirrored.add(p.mirrored);
    }
    Vec3 total{plain.x, plain.y, plain.z};
    if (const auto& u = plan.half_turn_axis) total += *u * (2 * dot(*u, Vec3{mirrored.x, mirrored.y, mirrored.z}));
    return total;
}

} // namespace evmc::physics
