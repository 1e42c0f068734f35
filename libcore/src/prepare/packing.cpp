// SPDX-License-Identifier: MIT
/// Random insertion of bidisperse spheres and the preparation time unit.
#include "core/prepare/packing.hpp"

#include "core/random/random_stream.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

namespace core::prepare {

void validate(const PackingSpec& spec)
{
    requireInRange(spec.count >= 2, "particles.count", static_cast<double>(spec.count), "an integer >= 2");
    requireInRange(spec.largeRadius > 0.0 && std::isfinite(spec.largeRadius), "particles.large-radius",
            spec.largeRadius, "a finite radius > 0 m");
    requireInRange(spec.sizeRatio > 0.0 && spec.sizeRatio <= 1.0, "particles.size-ratio", spec.sizeRatio,
            "0 < R_S/R_L <= 1");
    requireInRange(spec.largeFraction >= 0.0 && spec.largeFraction <= 1.0, "particles.large-fraction",
            spec.largeFraction, "0 <= fraction <= 1");
    // Random sequential addition of spheres saturates near φ = 0.38 (jamming limit of RSA).
    requireInRange(spec.insertionPhi > 0.0 && spec.insertionPhi <= 0.35, "packing.insertion-phi",
            spec.insertionPhi, "0 < phi <= 0.35 (random sequential addition saturates at 0.38)");
}

double preparationTimeUnit(const PackingSpec& spec, const contact::Material& material)
{
    const double diameter = 2.0 * spec.largeRadius;
    return diameter * std::sqrt(1e4 * material.density / ((4.0 / 3.0) * material.effectiveModulus()));
}

Insertion insertRandomly(const PackingSpec& spec, double density)
{
    validate(spec);
    const Index n = spec.count;
    const auto nLarge = static_cast<Index>(std::llround(spec.largeFraction * static_cast<double>(n)));
    Eigen::VectorXd radius(n);
    Eigen::VectorXi species(n);
    for (Index p = 0; p < n; ++p) {
        const bool large = p < nLarge;
        species[p] = large ? kLarge : kSmall;
        radius[p] = large ? spec.largeRadius : spec.sizeRatio * spec.largeRadius;
    }
    const double solid = (4.0 / 3.0) * std::numbers::pi * radius.array().cube().sum();
    const double length = std::cbrt(solid / spec.insertionPhi);
    Insertion out{ParticleSystem(n), Box(Vec3::Constant(length))};
    out.particles.setSpheres(radius, species, density);

    // Random sequential addition on a coarse grid of buckets (cell width ≥ 2 R_L): each trial
    // checks only the 27 neighbouring buckets.
    random::RandomStream rng(spec.seed, random::StreamId::Insertion);
    const int cellsPerAxis = std::max(1, static_cast<int>(length / (2.0 * spec.largeRadius)));
    const double cellWidth = length / cellsPerAxis;
    std::vector<std::vector<Index>> buckets(static_cast<std::size_t>(cellsPerAxis * cellsPerAxis * cellsPerAxis));
    const auto bucketOf = [&](int cx, int cy, int cz) {
        const auto wrapIndex = [&](int c) { return (c % cellsPerAxis + cellsPerAxis) % cellsPerAxis; };
        return static_cast<std::size_t>((wrapIndex(cz) * cellsPerAxis + wrapIndex(cy)) * cellsPerAxis + wrapIndex(cx));
    };
    constexpr int kMaxAttempts = 100000;
    for (Index p = 0; p < n; ++p) {
        bool placed = false;
        for (int attempt = 0; attempt < kMaxAttempts && !placed; ++attempt) {
            const Vec3 r(rng.uniform() * length, rng.uniform() * length, rng.uniform() * length);
            const int cx = std::min(static_cast<int>(r.x() / cellWidth), cellsPerAxis - 1);
            const int cy = std::min(static_cast<int>(r.y() / cellWidth), cellsPerAxis - 1);
            const int cz = std::min(static_cast<int>(r.z() / cellWidth), cellsPerAxis - 1);
            bool free = true;
            const int reach = cellsPerAxis >= 3 ? 1 : 0;
            for (int dz = -reach; dz <= reach && free; ++dz)
                for (int dy = -reach; dy <= reach && free; ++dy)
                    for (int dx = -reach; dx <= reach && free; ++dx) {
                        if (cellsPerAxis < 3 && (dx || dy || dz)) continue;
                        const auto& bucket = cellsPerAxis >= 3 ? buckets[bucketOf(cx + dx, cy + dy, cz + dz)] : buckets[0];
                        for (const Index q : bucket) {
                            const double contact = radius[p] + radius[q];
                            if (out.box.separation(r, out.particles.position.col(q)).dr.squaredNorm() < contact * contact) {
                                free = false;
                                break;
                            }
                        }
                    }
            if (free) {
                out.particles.position.col(p) = r;
                buckets[cellsPerAxis >= 3 ? bucketOf(cx, cy, cz) : 0].push_back(p);
                placed = true;
            }
        }
        if (!placed) {
            std::ostringstream msg;
            msg << "impossible insertion: sphere " << p << " of " << n << " found no free place after "
                << kMaxAttempts << " attempts at packing.insertion-phi = " << spec.insertionPhi
                << "; lower it";
            throw InputError(msg.str());
        }
    }
    // Number the spheres in rows along the flow, so that neighbours sit near each other in memory
    // from the first step on (bench/scaling: 3.1x the cost per particle-step at N = 10^5 in
    // placement order, 1.13x in rows).
    const std::vector<Index> order = flowRowOrder(out.particles.position, 2.0 * spec.largeRadius);
    Eigen::VectorXd rowRadius(n);
    Eigen::VectorXi rowSpecies(n);
    Eigen::Matrix3Xd rowPosition(3, n);
    for (Index p = 0; p < n; ++p) {
        const Index old = order[static_cast<std::size_t>(p)];
        rowRadius[p] = radius[old];
        rowSpecies[p] = species[old];
        rowPosition.col(p) = out.particles.position.col(old);
    }
    out.particles.setSpheres(rowRadius, rowSpecies, density);
    out.particles.position = rowPosition;
    return out;
}

std::vector<Index> flowRowOrder(const Eigen::Matrix3Xd& position, double slab)
{
    std::vector<Index> order(static_cast<std::size_t>(position.cols()));
    std::iota(order.begin(), order.end(), Index{0});
    const auto key = [&](Index p) {
        return std::tuple{std::floor(position(2, p) / slab), std::floor(position(1, p) / slab), position(0, p), p};
    };
    std::sort(order.begin(), order.end(), [&](Index a, Index b) { return key(a) < key(b); });
    return order;
}

} // namespace core::prepare
