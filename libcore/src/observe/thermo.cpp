// SPDX-License-Identifier: MIT
/// Pure observables of a particle state.
#include "core/observe/thermo.hpp"

#include <algorithm>

namespace core::observe {

namespace {
bool selected(const ParticleSystem& particles, Index p, int species)
{
    return species == kAll || particles.species[p] == species;
}
} // namespace

PressureTensor pressureTensor(const ParticleSystem& particles, const Box& box, const Mat3& virial)
{
    Mat3 kinetic = Mat3::Zero();
    for (Index p = 0; p < particles.size(); ++p) {
        const Vec3 c = particles.velocity.col(p);
        kinetic.noalias() += particles.mass[p] * c * c.transpose();
    }
    const double inverseVolume = 1.0 / box.volume();
    return {virial * inverseVolume, kinetic * inverseVolume};
}

double kineticEnergy(const ParticleSystem& particles, int species)
{
    double sum = 0.0;
    for (Index p = 0; p < particles.size(); ++p)
        if (selected(particles, p, species)) sum += particles.mass[p] * particles.velocity.col(p).squaredNorm();
    return 0.5 * sum;
}

double rotationalEnergy(const ParticleSystem& particles)
{
    if (!particles.hasRotation()) return 0.0;
    double sum = 0.0;
    for (Index p = 0; p < particles.size(); ++p)
        sum += particles.inertia[p] * particles.angularVelocity.col(p).squaredNorm();
    return 0.5 * sum;
}

double kineticTemperature(const ParticleSystem& particles, int species)
{
    double sum = 0.0;
    Index count = 0;
    for (Index p = 0; p < particles.size(); ++p) {
        if (!selected(particles, p, species)) continue;
        sum += particles.mass[p] * particles.velocity(2, p) * particles.velocity(2, p);
        ++count;
    }
    return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

Index countOf(const ParticleSystem& particles, int species)
{
    if (species == kAll) return particles.size();
    return (particles.species.array() == species).count();
}

Coordination coordination(const std::vector<neighbor::Pair>& contactPairs, Index n, int minContacts)
{
    std::vector<int> degree(static_cast<std::size_t>(n), 0);
    for (const auto& pair : contactPairs) {
        ++degree[static_cast<std::size_t>(pair.i)];
        ++degree[static_cast<std::size_t>(pair.j)];
    }
    std::vector<char> removed(static_cast<std::size_t>(n), 0);
    bool changed = true;
    while (changed) {
        changed = false;
        for (Index p = 0; p < n; ++p) {
            const auto k = static_cast<std::size_t>(p);
            if (!removed[k] && degree[k] < minContacts) {
                removed[k] = 1;
                changed = true;
            }
        }
        if (!changed) break;
        std::fill(degree.begin(), degree.end(), 0);
        for (const auto& pair : contactPairs) {
            const auto a = static_cast<std::size_t>(pair.i);
            const auto b = static_cast<std::size_t>(pair.j);
            if (removed[a] || removed[b]) continue;
            ++degree[a];
            ++degree[b];
        }
    }
    Coordination out{0.0, 0, 0};
    for (Index p = 0; p < n; ++p) out.rattlers += removed[static_cast<std::size_t>(p)];
    for (const auto& pair : contactPairs)
        if (!removed[static_cast<std::size_t>(pair.i)] && !removed[static_cast<std::size_t>(pair.j)]) ++out.contacts;
    const Index active = n - out.rattlers;
    out.meanContacts = active > 0 ? 2.0 * static_cast<double>(out.contacts) / static_cast<double>(active) : 0.0;
    return out;
}

std::vector<double> velocityProfile(const ParticleSystem& particles, const Box& box, double shearRate,
                                    int bins)
{
    std::vector<double> sum(static_cast<std::size_t>(bins), 0.0);
    std::vector<Index> count(static_cast<std::size_t>(bins), 0);
    const double height = box.length().y();
    for (Index p = 0; p < particles.size(); ++p) {
        const double y = particles.position(1, p);
        const int b = std::clamp(static_cast<int>(y / height * bins), 0, bins - 1);
        sum[static_cast<std::size_t>(b)] += particles.velocity(0, p) + shearRate * y;
        ++count[static_cast<std::size_t>(b)];
    }
    for (int b = 0; b < bins; ++b)
        if (count[static_cast<std::size_t>(b)] > 0) sum[static_cast<std::size_t>(b)] /= static_cast<double>(count[static_cast<std::size_t>(b)]);
    return sum;
}

double volumeFraction(const ParticleSystem& particles, const Box& box)
{
    return particles.solidVolume() / box.volume();
}

} // namespace core::observe
