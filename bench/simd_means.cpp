// SPDX-License-Identifier: MIT
/// Issue 26, step 1: which means for a SIMD pair loop? The frictionless Hertz normal force (elastic
/// + the damping of hertz.hpp) on the frictionless anchor packing, written several ways and timed
/// against the scalar pair loop of libcore:
///   scalar          accumulateContactForces<false>(FrictionlessHertz), the reference;
///   gccvec<W>       two passes: per-slot forces into structure-of-arrays buffers with GCC vector
///                   extensions (W = 4 under target avx2,fma; W = 8 under target avx512f), then a
///                   serial scatter in slot order (conflict-free, reproducible);
///   xsimd           the same pass 1 with xsimd::batch<double, xsimd::avx2>;
///   ...Short        the root chain shortened: a = √R*·√δ with √R* per pair, F_el ∝ δ√δ, and
///                   √(m* k_n) = c·√(√δ) with c = √(2E* m* √R*) per pair;
///   ...Rsqrt        and 1/r from a single-precision rsqrt plus Newton steps (r = r²·(1/r));
///   ...Xyzw         positions and velocities read as (x, y, z, pad) rows, transposed in registers;
///   ...Runs         pass 2 keeps each run of equal i in registers;
///   hwy...          pass 1 with Highway (AVX2 and AVX3 targets), when found;
///   twoPass1lane    the two-pass code with one lane (baseline ISA), to tell the split from SIMD.
/// Measurement only: nothing here is used by the engine. Run as
///   build-bench/bench/simd_means --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#ifndef GRANTHERM_SIMD_MEANS_COMMON
#define GRANTHERM_SIMD_MEANS_COMMON
#include "core/contact/contact_forces.hpp"
#include "core/io/lammps_data.hpp"
#include "core/simulation.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <immintrin.h>

namespace {

core::io::LammpsData packing()
{
    const core::contact::Material glass;
    const auto units = core::io::hertzReducedUnits(1e-4, glass.density, glass.effectiveModulus());
    const std::string file = std::string(GRANTHERM_DATA_DIR) + "/packings/sheared_f0_phi0.6623.data";
    return core::io::readLammpsData(file, units, 1e-3 / units.time);
}

constexpr double kDampingRatio = 0.21; // as kernels.cpp
constexpr std::size_t kMaxLanes = 8;   // slots are padded to a multiple of this

/// Per-slot constants in structure-of-arrays form (what a SIMD neighbour build would store).
/// Padding slots have i = j = 0 and contact distance 0: r² = 0 is never < 0, so they are never in
/// contact.
struct SlotArrays {
    std::vector<std::int32_t> i, j;
    std::vector<double> contactDistance, inverseContactDistance, effectiveRadius, sqrtEffectiveRadius,
        effectiveMass, inverseEffectiveMass, dampingFactor;
    std::size_t slots = 0;  ///< real slots
    std::size_t padded = 0; ///< slots rounded up to kMaxLanes
};

/// Box constants the lanes need.
struct BoxLanes {
    double lx, ly, lz, invLx, invLy, invLz, offset;
};

/// Per-slot force on i (−force on j), and the monitor extremes of the pass.
struct SlotForces {
    std::vector<double> fx, fy, fz;
};
struct Extremes {
    double maxRelativeOverlap = 0.0;
    double maxStiffnessPerMass = 0.0;
};

struct Fixture {
    core::io::LammpsData data;
    core::contact::FrictionlessHertz law;
    core::neighbor::NeighborList list{1e-5};
    SlotArrays soa;
    BoxLanes boxLanes{};
    Eigen::Matrix3Xd referenceForce;
    double modulus = 0.0;

    Fixture() : data(packing()), law{core::contact::Hertz{{core::contact::Material{}.effectiveModulus(), kDampingRatio}}, {}}
    {
        list.build(data.particles, data.box);
        modulus = law.normal.params.effectiveModulus;
        const auto& pairs = list.pairs();
        const auto& pc = list.constants();
        soa.slots = pairs.size();
        soa.padded = (soa.slots + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
        auto resize = [&](auto& v) { v.assign(soa.padded, 0); };
        resize(soa.i), resize(soa.j), resize(soa.contactDistance), resize(soa.inverseContactDistance),
            resize(soa.effectiveRadius), resize(soa.sqrtEffectiveRadius), resize(soa.effectiveMass),
            resize(soa.inverseEffectiveMass), resize(soa.dampingFactor);
        for (std::size_t s = 0; s < soa.slots; ++s) {
            soa.i[s] = pairs[s].i;
            soa.j[s] = pairs[s].j;
            soa.contactDistance[s] = pc[s].contactDistance;
            soa.inverseContactDistance[s] = pc[s].inverseContactDistance;
            soa.effectiveRadius[s] = pc[s].effectiveRadius;
            soa.sqrtEffectiveRadius[s] = std::sqrt(pc[s].effectiveRadius);
            soa.effectiveMass[s] = pc[s].effectiveMass;
            soa.inverseEffectiveMass[s] = pc[s].inverseEffectiveMass;
            soa.dampingFactor[s] =
                -2.0 * kDampingRatio * std::sqrt(2.0 * modulus * pc[s].effectiveMass * soa.sqrtEffectiveRadius[s]);
        }
        const auto& b = data.box;
        boxLanes = {b.length().x(), b.length().y(), b.length().z(),      1.0 / b.length().x(),
                    1.0 / b.length().y(), 1.0 / b.length().z(), b.offset()};
        data.particles.force.setZero();
        core::contact::ContactStoreFor<core::contact::FrictionlessHertz> store;
        store.remap({}, list.pairs());
        (void)core::contact::accumulateContactForces<false>(law, data.particles, data.box, list, store, 0.0, 1e-9);
        referenceForce = data.particles.force;
        const auto summary =
            core::contact::accumulateContactForces<true>(law, data.particles, data.box, list, store, 0.0, 1e-9);
        contacts = summary.contacts;
    }
    core::Index contacts = 0;
};

Fixture& fixture()
{
    static Fixture f;
    return f;
}

} // namespace
#endif

// ---- Highway: this file includes itself once per target through hwy/foreach_target.h; the part
// above is compiled once (its guard), the Highway kernel once per target, the rest once (HWY_ONCE).
#ifdef GRANTHERM_HAVE_HWY
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE GRANTHERM_SIMD_MEANS_SELF
#include <hwy/foreach_target.h> // IWYU pragma: keep
#include <hwy/highway.h>
HWY_BEFORE_NAMESPACE();
namespace hwykernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <bool kShort>
Extremes pass1(const SlotArrays& soa, const BoxLanes& bl, const double* pos, const double* vel, double modulus,
               double dampingRatio, double shearRate, SlotForces& out)
{
    const hn::ScalableTag<double> d;
    const std::size_t w = hn::Lanes(d);
    const auto zero = hn::Zero(d);
    auto maxRel = zero, maxStiff = zero;
    HWY_ALIGN double g[12][kMaxLanes];
    for (std::size_t s = 0; s < soa.padded; s += w) {
        for (std::size_t k = 0; k < w; ++k) {
            const std::size_t a = 3 * static_cast<std::size_t>(soa.i[s + k]);
            const std::size_t b = 3 * static_cast<std::size_t>(soa.j[s + k]);
            for (std::size_t c = 0; c < 3; ++c) {
                g[c][k] = pos[a + c];
                g[3 + c][k] = pos[b + c];
                g[6 + c][k] = vel[a + c];
                g[9 + c][k] = vel[b + c];
            }
        }
        auto ld = [&](int c) { return hn::Load(d, g[c]); };
        const auto cd = hn::LoadU(d, &soa.contactDistance[s]);
        auto dx = ld(0) - ld(3), dy = ld(1) - ld(4), dz = ld(2) - ld(5);
        const auto ny = hn::Round(dy * hn::Set(d, bl.invLy));
        dy = dy - ny * hn::Set(d, bl.ly);
        dx = dx - ny * hn::Set(d, bl.offset);
        dx = dx - hn::Round(dx * hn::Set(d, bl.invLx)) * hn::Set(d, bl.lx);
        dz = dz - hn::Round(dz * hn::Set(d, bl.invLz)) * hn::Set(d, bl.lz);
        const auto dvx = ld(6) - ld(9) + hn::Set(d, shearRate) * dy, dvy = ld(7) - ld(10), dvz = ld(8) - ld(11);
        const auto r2 = dx * dx + (dy * dy + dz * dz);
        const auto in = hn::Lt(r2, cd * cd);
        const auto r = hn::Sqrt(r2);
        const auto inv = hn::Set(d, 1.0) / r;
        const auto overlap = hn::IfThenElseZero(in, cd - r);
        const auto nx = dx * inv, nyv = dy * inv, nz = dz * inv;
        const auto vn = dvx * nx + (dvy * nyv + dvz * nz);
        hn::Vec<decltype(d)> fn, k;
        if constexpr (kShort) {
            const auto root = hn::Sqrt(overlap);
            k = hn::Set(d, 2.0 * modulus) * hn::LoadU(d, &soa.sqrtEffectiveRadius[s]) * root;
            fn = hn::Set(d, 2.0 / 3.0) * k * overlap + hn::LoadU(d, &soa.dampingFactor[s]) * hn::Sqrt(root) * vn;
        } else {
            k = hn::Set(d, 2.0 * modulus) * hn::Sqrt(hn::LoadU(d, &soa.effectiveRadius[s]) * overlap);
            fn = hn::Set(d, 2.0 / 3.0) * k * overlap +
                 hn::Set(d, -2.0 * dampingRatio) * hn::Sqrt(hn::LoadU(d, &soa.effectiveMass[s]) * k) * vn;
        }
        fn = hn::Max(fn, zero);
        hn::StoreU(hn::IfThenElseZero(in, fn * nx), d, &out.fx[s]);
        hn::StoreU(hn::IfThenElseZero(in, fn * nyv), d, &out.fy[s]);
        hn::StoreU(hn::IfThenElseZero(in, fn * nz), d, &out.fz[s]);
        maxRel = hn::Max(maxRel, overlap * hn::LoadU(d, &soa.inverseContactDistance[s]));
        maxStiff = hn::Max(maxStiff, k * hn::LoadU(d, &soa.inverseEffectiveMass[s]));
    }
    return {hn::GetLane(hn::MaxOfLanes(d, maxRel)), hn::GetLane(hn::MaxOfLanes(d, maxStiff))};
}

} // namespace HWY_NAMESPACE
} // namespace hwykernel
HWY_AFTER_NAMESPACE();
#endif

#if !defined(GRANTHERM_HAVE_HWY) || HWY_ONCE
namespace {

/// Pass 2: the serial scatter in slot order (the same order of additions as the scalar loop).
void scatter(const SlotArrays& soa, const SlotForces& sf, Eigen::Matrix3Xd& force)
{
    double* f = force.data();
    for (std::size_t s = 0; s < soa.slots; ++s) {
        const std::size_t i = 3 * static_cast<std::size_t>(soa.i[s]);
        const std::size_t j = 3 * static_cast<std::size_t>(soa.j[s]);
        f[i] += sf.fx[s];
        f[i + 1] += sf.fy[s];
        f[i + 2] += sf.fz[s];
        f[j] -= sf.fx[s];
        f[j + 1] -= sf.fy[s];
        f[j + 2] -= sf.fz[s];
    }
}

/// Pass 2, i-runs kept in registers: the list is sorted by i, so the additions to particle i of
/// one run are summed in a register from its loaded value (the same additions in the same order as
/// scatter(), hence the same bits) and stored once; only the j side goes through memory. This
/// removes the store-to-load chain on f_i from slot to slot.
void scatterRuns(const SlotArrays& soa, const SlotForces& sf, Eigen::Matrix3Xd& force)
{
    double* f = force.data();
    std::size_t s = 0;
    while (s < soa.slots) {
        const std::int32_t pi = soa.i[s];
        const std::size_t i = 3 * static_cast<std::size_t>(pi);
        double fx = f[i], fy = f[i + 1], fz = f[i + 2];
        for (; s < soa.slots && soa.i[s] == pi; ++s) {
            const std::size_t j = 3 * static_cast<std::size_t>(soa.j[s]);
            fx += sf.fx[s];
            fy += sf.fy[s];
            fz += sf.fz[s];
            f[j] -= sf.fx[s];
            f[j + 1] -= sf.fy[s];
            f[j + 2] -= sf.fz[s];
        }
        f[i] = fx, f[i + 1] = fy, f[i + 2] = fz;
    }
}

// The sums r² and v·n are associated as x + (y + z): Eigen's unrolled scalar reduction of a
// 3-vector (libcore builds with EIGEN_DONT_VECTORIZE) splits it so, and the same order gives the
// scalar loop's bits.

// ---- GCC vector extensions. The kernel body is one macro, expanded once per target region: a
// function must carry the target itself for the intrinsics (sqrt, rsqrt) to inline into it.
// Rounding to the nearest integer by the 1.5·2⁵² trick (exact for |x| < 2⁵¹; no -ffast-math).
#define GRANTHERM_GCCVEC_PASS1(V, M, W)                                                                            \
    template <bool kShort, bool kRsqrt, bool kXyzw = false>                                                        \
    Extremes pass1(const SlotArrays& soa, const BoxLanes& bl, const double* pos, const double* vel, double modulus, \
                   double dampingRatio, double shearRate, SlotForces& out)                                         \
    {                                                                                                              \
        const V zero = V{} * 0.0;                                                                                  \
        const V magic = zero + 0x1.8p52;                                                                           \
        V maxRel = zero, maxStiff = zero;                                                                          \
        for (std::size_t s = 0; s < soa.padded; s += W) {                                                          \
            V xi, yi, zi, xj, yj, zj, uxi, uyi, uzi, uxj, uyj, uzj;                                                \
            if constexpr (kXyzw) {                                                                                 \
                gatherXyzw(pos, &soa.i[s], xi, yi, zi);                                                            \
                gatherXyzw(pos, &soa.j[s], xj, yj, zj);                                                            \
                gatherXyzw(vel, &soa.i[s], uxi, uyi, uzi);                                                         \
                gatherXyzw(vel, &soa.j[s], uxj, uyj, uzj);                                                         \
            } else                                                                                                 \
            for (std::size_t k = 0; k < W; ++k) {                                                                  \
                const std::size_t a = 3 * static_cast<std::size_t>(soa.i[s + k]);                                  \
                const std::size_t b = 3 * static_cast<std::size_t>(soa.j[s + k]);                                  \
                xi[k] = pos[a], yi[k] = pos[a + 1], zi[k] = pos[a + 2];                                            \
                xj[k] = pos[b], yj[k] = pos[b + 1], zj[k] = pos[b + 2];                                            \
                uxi[k] = vel[a], uyi[k] = vel[a + 1], uzi[k] = vel[a + 2];                                         \
                uxj[k] = vel[b], uyj[k] = vel[b + 1], uzj[k] = vel[b + 2];                                         \
            }                                                                                                      \
            V cd, invCd, invM;                                                                                     \
            std::memcpy(&cd, &soa.contactDistance[s], sizeof(V));                                                  \
            std::memcpy(&invCd, &soa.inverseContactDistance[s], sizeof(V));                                        \
            std::memcpy(&invM, &soa.inverseEffectiveMass[s], sizeof(V));                                           \
            V dx = xi - xj, dy = yi - yj, dz = zi - zj;                                                            \
            const V ny = (dy * bl.invLy + magic) - magic;                                                          \
            dy -= ny * bl.ly;                                                                                      \
            dx -= ny * bl.offset;                                                                                  \
            dx -= ((dx * bl.invLx + magic) - magic) * bl.lx;                                                       \
            dz -= ((dz * bl.invLz + magic) - magic) * bl.lz;                                                       \
            const V dvx = uxi - uxj + shearRate * dy, dvy = uyi - uyj, dvz = uzi - uzj;                            \
            const V r2 = dx * dx + (dy * dy + dz * dz);                                                              \
            const M in = r2 < cd * cd;                                                                             \
            V r, inv;                                                                                              \
            if constexpr (kRsqrt) {                                                                                \
                inv = rsqrtNewton(in ? r2 : zero + 1.0);                                                           \
                r = r2 * inv;                                                                                      \
            } else {                                                                                               \
                r = vsqrt(r2);                                                                                     \
                inv = 1.0 / r;                                                                                     \
            }                                                                                                      \
            const V overlap = in ? cd - r : zero;                                                                  \
            const V nx = dx * inv, nyv = dy * inv, nz = dz * inv;                                                  \
            const V vn = dvx * nx + (dvy * nyv + dvz * nz);                                                          \
            V fn, k;                                                                                               \
            if constexpr (kShort) {                                                                                \
                V sqrtR, damp;                                                                                     \
                std::memcpy(&sqrtR, &soa.sqrtEffectiveRadius[s], sizeof(V));                                       \
                std::memcpy(&damp, &soa.dampingFactor[s], sizeof(V));                                              \
                const V root = vsqrt(overlap);                                                                     \
                k = (2.0 * modulus) * sqrtR * root;                                                                \
                fn = (2.0 / 3.0) * k * overlap + damp * vsqrt(root) * vn;                                          \
            } else {                                                                                               \
                V reff, meff;                                                                                      \
                std::memcpy(&reff, &soa.effectiveRadius[s], sizeof(V));                                            \
                std::memcpy(&meff, &soa.effectiveMass[s], sizeof(V));                                              \
                k = 2.0 * modulus * vsqrt(reff * overlap);                                                         \
                fn = (2.0 / 3.0) * k * overlap + (-2.0 * dampingRatio) * vsqrt(meff * k) * vn;                     \
            }                                                                                                      \
            fn = fn > zero ? fn : zero;                                                                            \
            const V fx = in ? fn * nx : zero, fy = in ? fn * nyv : zero, fz = in ? fn * nz : zero;                 \
            std::memcpy(&out.fx[s], &fx, sizeof(V));                                                               \
            std::memcpy(&out.fy[s], &fy, sizeof(V));                                                               \
            std::memcpy(&out.fz[s], &fz, sizeof(V));                                                               \
            const V rel = overlap * invCd;                                                                         \
            maxRel = rel > maxRel ? rel : maxRel;                                                                  \
            const V stiff = k * invM;                                                                              \
            maxStiff = stiff > maxStiff ? stiff : maxStiff;                                                        \
        }                                                                                                          \
        Extremes e;                                                                                                \
        for (std::size_t k = 0; k < W; ++k) {                                                                      \
            e.maxRelativeOverlap = std::max(e.maxRelativeOverlap, maxRel[k]);                                      \
            e.maxStiffnessPerMass = std::max(e.maxStiffnessPerMass, maxStiff[k]);                                  \
        }                                                                                                          \
        return e;                                                                                                  \
    }

/// One lane, baseline ISA: the same two-pass code without SIMD, to tell the split from the lanes.
namespace lane1 {
typedef double V __attribute__((vector_size(8)));
typedef long long M __attribute__((vector_size(8)));
[[gnu::always_inline]] inline V vsqrt(V x) { return V{std::sqrt(x[0])}; }
[[gnu::always_inline]] inline V rsqrtNewton(V x) { return V{1.0 / std::sqrt(x[0])}; }
[[gnu::always_inline]] inline void gatherXyzw(const double* base, const std::int32_t* idx, V& x, V& y, V& z)
{
    x = V{base[4 * idx[0]]}, y = V{base[4 * idx[0] + 1]}, z = V{base[4 * idx[0] + 2]};
}
GRANTHERM_GCCVEC_PASS1(V, M, 1)
} // namespace lane1

#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace avx2 {
typedef double V __attribute__((vector_size(32)));
typedef long long M __attribute__((vector_size(32)));
[[gnu::always_inline]] inline V vsqrt(V x) { return reinterpret_cast<V>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x))); }
/// 1/√x from the 12-bit single-precision estimate and two Newton steps in double.
[[gnu::always_inline]] inline V rsqrtNewton(V x)
{
    V y = reinterpret_cast<V>(_mm256_cvtps_pd(_mm_rsqrt_ps(_mm256_cvtpd_ps(reinterpret_cast<__m256d>(x)))));
    const V half = x * 0.5;
    y = y * (1.5 - half * y * y);
    y = y * (1.5 - half * y * y);
    return y;
}
/// x, y, z of particles idx[0..3] from an (x, y, z, pad) array: four 256-bit loads and a 4×4
/// transpose (the pad lane is dropped) instead of twelve scalar loads and inserts.
[[gnu::always_inline]] inline void gatherXyzw(const double* base, const std::int32_t* idx, V& x, V& y, V& z)
{
    const __m256d r0 = _mm256_loadu_pd(base + 4 * idx[0]), r1 = _mm256_loadu_pd(base + 4 * idx[1]);
    const __m256d r2 = _mm256_loadu_pd(base + 4 * idx[2]), r3 = _mm256_loadu_pd(base + 4 * idx[3]);
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    x = reinterpret_cast<V>(_mm256_permute2f128_pd(t0, t2, 0x20));
    y = reinterpret_cast<V>(_mm256_permute2f128_pd(t1, t3, 0x20));
    z = reinterpret_cast<V>(_mm256_permute2f128_pd(t0, t2, 0x31));
}
GRANTHERM_GCCVEC_PASS1(V, M, 4)
} // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx2,fma,avx512f")
namespace avx512 {
typedef double V __attribute__((vector_size(64)));
typedef long long M __attribute__((vector_size(64)));
[[gnu::always_inline]] inline V vsqrt(V x) { return reinterpret_cast<V>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(x))); }
/// 1/√x from AVX-512F's 14-bit double estimate and two Newton steps.
[[gnu::always_inline]] inline V rsqrtNewton(V x)
{
    V y = reinterpret_cast<V>(_mm512_rsqrt14_pd(reinterpret_cast<__m512d>(x)));
    const V half = x * 0.5;
    y = y * (1.5 - half * y * y);
    y = y * (1.5 - half * y * y);
    return y;
}
/// As avx2::gatherXyzw for eight particles: two 4×4 transposes joined into 512-bit registers.
[[gnu::always_inline]] inline void gatherXyzw(const double* base, const std::int32_t* idx, V& x, V& y, V& z)
{
    __m256d h[2][3];
    for (int half = 0; half < 2; ++half) {
        const std::int32_t* q = idx + 4 * half;
        const __m256d r0 = _mm256_loadu_pd(base + 4 * q[0]), r1 = _mm256_loadu_pd(base + 4 * q[1]);
        const __m256d r2 = _mm256_loadu_pd(base + 4 * q[2]), r3 = _mm256_loadu_pd(base + 4 * q[3]);
        const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
        const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
        h[half][0] = _mm256_permute2f128_pd(t0, t2, 0x20);
        h[half][1] = _mm256_permute2f128_pd(t1, t3, 0x20);
        h[half][2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    }
    x = reinterpret_cast<V>(_mm512_insertf64x4(_mm512_castpd256_pd512(h[0][0]), h[1][0], 1));
    y = reinterpret_cast<V>(_mm512_insertf64x4(_mm512_castpd256_pd512(h[0][1]), h[1][1], 1));
    z = reinterpret_cast<V>(_mm512_insertf64x4(_mm512_castpd256_pd512(h[0][2]), h[1][2], 1));
}
GRANTHERM_GCCVEC_PASS1(V, M, 8)
} // namespace avx512
#pragma GCC pop_options

} // namespace

// ---- xsimd, AVX2 only. xsimd selects its kernels by the predefined __AVX2__/__FMA__ macros,
// which the target pragma sets for the code that follows it (all standard headers are already in).
#ifdef GRANTHERM_HAVE_XSIMD
#pragma GCC push_options
#pragma GCC target("avx2,fma")
// GCC's target pragma does not define the __AVX2__ family for the preprocessor, and xsimd 8
// enables an architecture only through them: define them for xsimd's configuration.
#define __SSE3__ 1
#define __SSSE3__ 1
#define __SSE4_1__ 1
#define __SSE4_2__ 1
#define __AVX__ 1
#define __AVX2__ 1
#define __FMA__ 1
#include <xsimd/xsimd.hpp>
namespace {
namespace xs {
using B = xsimd::batch<double, xsimd::avx2>;
constexpr std::size_t W = B::size;

template <bool kShort>
Extremes pass1(const SlotArrays& soa, const BoxLanes& bl, const double* pos, const double* vel, double modulus,
               double dampingRatio, double shearRate, SlotForces& out)
{
    const B zero(0.0);
    B maxRel = zero, maxStiff = zero;
    for (std::size_t s = 0; s < soa.padded; s += W) {
        alignas(32) double g[12][W];
        for (std::size_t k = 0; k < W; ++k) {
            const std::size_t a = 3 * static_cast<std::size_t>(soa.i[s + k]);
            const std::size_t b = 3 * static_cast<std::size_t>(soa.j[s + k]);
            for (std::size_t c = 0; c < 3; ++c) {
                g[c][k] = pos[a + c];
                g[3 + c][k] = pos[b + c];
                g[6 + c][k] = vel[a + c];
                g[9 + c][k] = vel[b + c];
            }
        }
        auto ld = [&](int c) { return B::load_aligned(g[c]); };
        const B cd = B::load_unaligned(&soa.contactDistance[s]);
        const B invCd = B::load_unaligned(&soa.inverseContactDistance[s]);
        const B invM = B::load_unaligned(&soa.inverseEffectiveMass[s]);
        B dx = ld(0) - ld(3), dy = ld(1) - ld(4), dz = ld(2) - ld(5);
        const B ny = xsimd::nearbyint(dy * bl.invLy);
        dy -= ny * bl.ly;
        dx -= ny * bl.offset;
        dx -= xsimd::nearbyint(dx * bl.invLx) * bl.lx;
        dz -= xsimd::nearbyint(dz * bl.invLz) * bl.lz;
        const B dvx = ld(6) - ld(9) + shearRate * dy, dvy = ld(7) - ld(10), dvz = ld(8) - ld(11);
        const B r2 = dx * dx + (dy * dy + dz * dz);
        const auto in = r2 < cd * cd;
        const B r = xsimd::sqrt(r2);
        const B inv = 1.0 / r;
        const B overlap = xsimd::select(in, cd - r, zero);
        const B nx = dx * inv, nyv = dy * inv, nz = dz * inv;
        const B vn = dvx * nx + (dvy * nyv + dvz * nz);
        B fn, k;
        if constexpr (kShort) {
            const B root = xsimd::sqrt(overlap);
            k = (2.0 * modulus) * B::load_unaligned(&soa.sqrtEffectiveRadius[s]) * root;
            fn = (2.0 / 3.0) * k * overlap + B::load_unaligned(&soa.dampingFactor[s]) * xsimd::sqrt(root) * vn;
        } else {
            k = 2.0 * modulus * xsimd::sqrt(B::load_unaligned(&soa.effectiveRadius[s]) * overlap);
            fn = (2.0 / 3.0) * k * overlap +
                 (-2.0 * dampingRatio) * xsimd::sqrt(B::load_unaligned(&soa.effectiveMass[s]) * k) * vn;
        }
        fn = xsimd::max(fn, zero);
        xsimd::select(in, fn * nx, zero).store_unaligned(&out.fx[s]);
        xsimd::select(in, fn * nyv, zero).store_unaligned(&out.fy[s]);
        xsimd::select(in, fn * nz, zero).store_unaligned(&out.fz[s]);
        maxRel = xsimd::max(maxRel, overlap * invCd);
        maxStiff = xsimd::max(maxStiff, k * invM);
    }
    alignas(32) double a[W], b[W];
    maxRel.store_aligned(a);
    maxStiff.store_aligned(b);
    return {*std::max_element(a, a + W), *std::max_element(b, b + W)};
}
} // namespace xs
} // namespace
#pragma GCC pop_options
#endif

namespace {

using Pass1 = Extremes (*)(const SlotArrays&, const BoxLanes&, const double*, const double*, double, double, double,
                           SlotForces&);

/// Force error against the scalar loop: max over particles of |ΔF_p|/|F_p| (particles with a
/// non-zero reference force) and max |ΔF_p| over the mean |F_p|.
void setErrorCounters(benchmark::State& state, const Eigen::Matrix3Xd& force, const Eigen::Matrix3Xd& reference)
{
    double maxRel = 0.0, maxAbs = 0.0, mean = 0.0;
    for (Eigen::Index p = 0; p < reference.cols(); ++p) {
        const double ref = reference.col(p).norm();
        const double diff = (force.col(p) - reference.col(p)).norm();
        mean += ref;
        maxAbs = std::max(maxAbs, diff);
        if (ref > 0.0) maxRel = std::max(maxRel, diff / ref);
    }
    mean /= static_cast<double>(reference.cols());
    state.counters["max_rel_err"] = maxRel;
    state.counters["max_err_over_mean_F"] = maxAbs / mean;
    state.counters["particles_not_bit_identical"] = static_cast<double>((force.array() != reference.array()).colwise().any().count());
}

void setRateCounters(benchmark::State& state, const Fixture& f)
{
    state.counters["ns_per_slot"] = benchmark::Counter(static_cast<double>(f.soa.slots),
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(f.data.particles.size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}

void scalar(benchmark::State& state)
{
    Fixture& f = fixture();
    core::contact::ContactStoreFor<core::contact::FrictionlessHertz> store;
    store.remap({}, f.list.pairs());
    for (auto _ : state) {
        f.data.particles.force.setZero();
        auto summary =
            core::contact::accumulateContactForces<false>(f.law, f.data.particles, f.data.box, f.list, store, 0.0, 1e-9);
        benchmark::DoNotOptimize(summary);
    }
    setRateCounters(state, f);
    setErrorCounters(state, f.data.particles.force, f.referenceForce);
}

/// What a timed iteration does: both passes, or one of them (the breakdown).
enum class Passes { both, first, second, bothRuns, secondRuns };

/// Copies a 3×N array into an (x, y, z, 0) array of 4N doubles.
void toXyzw(const Eigen::Matrix3Xd& a, std::vector<double>& out)
{
    out.resize(4 * static_cast<std::size_t>(a.cols()));
    for (Eigen::Index p = 0; p < a.cols(); ++p) {
        const auto q = 4 * static_cast<std::size_t>(p);
        out[q] = a(0, p), out[q + 1] = a(1, p), out[q + 2] = a(2, p), out[q + 3] = 0.0;
    }
}

/// @param xyzw pass 1 reads positions and velocities from (x, y, z, pad) copies; the copies are
///        made inside the timed loop (an engine would keep that layout instead)
void twoPass(benchmark::State& state, Pass1 pass1, bool xyzw, Passes passes)
{
    Fixture& f = fixture();
    SlotForces sf;
    sf.fx.assign(f.soa.padded, 0.0), sf.fy.assign(f.soa.padded, 0.0), sf.fz.assign(f.soa.padded, 0.0);
    auto& particles = f.data.particles;
    std::vector<double> pos4, vel4;
    auto first = [&] {
        const double* pos = particles.position.data();
        const double* vel = particles.velocity.data();
        if (xyzw) {
            toXyzw(particles.position, pos4);
            toXyzw(particles.velocity, vel4);
            pos = pos4.data(), vel = vel4.data();
        }
        return pass1(f.soa, f.boxLanes, pos, vel, f.modulus, kDampingRatio, 0.0, sf);
    };
    const bool secondOnly = passes == Passes::second || passes == Passes::secondRuns;
    if (secondOnly) (void)first();
    for (auto _ : state) {
        particles.force.setZero();
        if (!secondOnly) {
            Extremes e = first();
            benchmark::DoNotOptimize(e);
        }
        if (passes == Passes::both || passes == Passes::second) scatter(f.soa, sf, particles.force);
        if (passes == Passes::bothRuns || passes == Passes::secondRuns) scatterRuns(f.soa, sf, particles.force);
        benchmark::ClobberMemory();
    }
    setRateCounters(state, f);
    if (passes == Passes::first) scatter(f.soa, sf, particles.force);
    setErrorCounters(state, particles.force, f.referenceForce);
}

void reg(const char* name, Pass1 pass1, bool xyzw = false, Passes passes = Passes::both)
{
    benchmark::RegisterBenchmark(name, twoPass, pass1, xyzw, passes);
}

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    std::printf("cpu: avx2=%d fma=%d avx512f=%d; xsimd %s\n", __builtin_cpu_supports("avx2"),
                __builtin_cpu_supports("fma"), __builtin_cpu_supports("avx512f"),
#ifdef GRANTHERM_HAVE_XSIMD
                "built in"
#else
                "not found at configure time: the xsimd kernels are skipped"
#endif
    );
    std::printf("slots %zu (in contact %td), particles %td, Lees-Edwards offset %g of L_x\n", fixture().soa.slots,
                static_cast<std::ptrdiff_t>(fixture().contacts), static_cast<std::ptrdiff_t>(fixture().data.particles.size()),
                fixture().boxLanes.offset * fixture().boxLanes.invLx);
    benchmark::RegisterBenchmark("scalar", scalar);
    reg("twoPass1lane", &lane1::pass1<false, false>);
#ifdef GRANTHERM_HAVE_HWY
#if HWY_TARGETS & HWY_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        reg("hwyAvx2", &hwykernel::N_AVX2::pass1<false>);
        reg("hwyAvx2Short", &hwykernel::N_AVX2::pass1<true>);
    }
#endif
#if HWY_TARGETS & HWY_AVX3
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512bw")) {
        reg("hwyAvx3", &hwykernel::N_AVX3::pass1<false>);
        reg("hwyAvx3Short", &hwykernel::N_AVX3::pass1<true>);
    }
#endif
#endif
    reg("twoPass1laneRuns", &lane1::pass1<false, false>, false, Passes::bothRuns);
    reg("twoPass1laneXyzwRuns", &lane1::pass1<false, false, true>, true, Passes::bothRuns);
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        reg("gccvec4", &avx2::pass1<false, false>);
        reg("gccvec4/pass1only", &avx2::pass1<false, false>, false, Passes::first);
        reg("gccvec4/pass2only", &avx2::pass1<false, false>, false, Passes::second);
        reg("gccvec4Short", &avx2::pass1<true, false>);
        reg("gccvec4Rsqrt", &avx2::pass1<false, true>);
        reg("gccvec4ShortRsqrt", &avx2::pass1<true, true>);
        reg("gccvec4Xyzw", &avx2::pass1<false, false, true>, true);
        reg("gccvec4Xyzw/pass1only", &avx2::pass1<false, false, true>, true, Passes::first);
        reg("gccvec4XyzwShort", &avx2::pass1<true, false, true>, true);
        reg("gccvec4/pass2runsOnly", &avx2::pass1<false, false>, false, Passes::secondRuns);
        reg("gccvec4XyzwRuns", &avx2::pass1<false, false, true>, true, Passes::bothRuns);
        reg("gccvec4XyzwShortRuns", &avx2::pass1<true, false, true>, true, Passes::bothRuns);
#ifdef GRANTHERM_HAVE_XSIMD
        reg("xsimdAvx2", &xs::pass1<false>);
        reg("xsimdAvx2Short", &xs::pass1<true>);
#endif
    }
    if (__builtin_cpu_supports("avx512f")) {
        reg("gccvec8", &avx512::pass1<false, false>);
        reg("gccvec8Short", &avx512::pass1<true, false>);
        reg("gccvec8ShortRsqrt", &avx512::pass1<true, true>);
        reg("gccvec8Xyzw", &avx512::pass1<false, false, true>, true);
        reg("gccvec8XyzwShort", &avx512::pass1<true, false, true>, true);
        reg("gccvec8XyzwRuns", &avx512::pass1<false, false, true>, true, Passes::bothRuns);
        reg("gccvec8XyzwShortRuns", &avx512::pass1<true, false, true>, true, Passes::bothRuns);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

#endif
