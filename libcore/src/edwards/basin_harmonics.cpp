// SPDX-License-Identifier: MIT
/// The harmonic basin of a minimum: rattlers, backbone spectrum, cages, stress.
#include "core/edwards/basin_harmonics.hpp"

#include "core/neighbor/neighbor_list.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <array>
#include <deque>

namespace core::edwards {

namespace {

/// Spheres with fewer than 4 contacts among the others kept, removed until none is left: the
/// frictionless backbone (a sphere needs d + 1 = 4 contacts to be held). true = backbone.
std::vector<bool> findBackbone(const Landscape& l, Index n)
{
    std::vector<bool> kept(static_cast<std::size_t>(n), true);
    for (bool changed = true; changed;) {
        changed = false;
        std::vector<int> contacts(static_cast<std::size_t>(n), 0);
        for (const LandscapeContact& c : l.contacts) {
            const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
            if (kept[i] && kept[j]) ++contacts[i], ++contacts[j];
        }
        for (std::size_t p = 0; p < kept.size(); ++p)
            if (kept[p] && contacts[p] < 4) kept[p] = false, changed = true;
    }
    return kept;
}

/// Volume [m³] of the free region around rattler r: the connected set of positions, containing its
/// own, where it overlaps no backbone sphere. Voxels of a cube centred on the sphere, flood-filled
/// from the centre; the cube starts at 0.04 R and doubles while the region reaches its faces, so
/// the cage spans at least a quarter of the last cube (resolution error ~ surface × voxel); it
/// shrinks first, by 4 at a time, while no voxel next to the centre is free (a rattler wedged
/// within nanometres of its walls), and a region thinner than the voxels of a coarser cube keeps
/// the finer cube's volume. NaN when even at 1e-7 R nothing is free (it is pressed by contacts: a
/// mechanism, not a rattler in a cage).
double cageVolume(const ParticleSystem& p, const Box& box, const std::vector<bool>& backbone, Index r, Index samplesPerAxis)
{
    const Vec3 centre = p.position.col(r);
    const double radius = p.radius(r);
    const double maxRadius = p.radius.maxCoeff();
    const Index m = samplesPerAxis;
    std::vector<PairImage> images;
    bool refined = false, seeded = false;
    double lastVolume = std::nan("");
    for (double half = 0.02 * radius; half < 0.5 * box.length().minCoeff(); half *= 2.0) {
        if (half < 1e-7 * radius) return std::nan(""); // no free point even 1e-7 R from the centre: pressed
        // The backbone images that can reach the cube.
        struct Wall {
            Vec3 offset;    ///< backbone centre − rattler centre [m]
            double reach;   ///< R_r + R_b [m]
        };
        std::vector<Wall> walls;
        const double range = std::sqrt(3.0) * half + radius + maxRadius;
        for (Index b = 0; b < p.size(); ++b) {
            if (!backbone[static_cast<std::size_t>(b)]) continue;
            box.imageSeparations(p.position.col(b), centre, range, images);
            for (const PairImage& im : images) walls.push_back({im.dr, radius + p.radius(b)});
        }
        const double voxel = 2.0 * half / static_cast<double>(m);
        const auto at = [&](Index a, Index b, Index c) {
            return Vec3(-half + (static_cast<double>(a) + 0.5) * voxel, -half + (static_cast<double>(b) + 0.5) * voxel,
                        -half + (static_cast<double>(c) + 0.5) * voxel);
        };
        const auto isFree = [&](const Vec3& x) {
            for (const Wall& w : walls)
                if ((x - w.offset).squaredNorm() < w.reach * w.reach) return false;
            return true;
        };
        // Flood fill from a free one of the 8 voxels around the centre (a sphere with a contact
        // of vanishing force at the minimum still touches it, so the centre itself may not be free).
        std::deque<std::array<Index, 3>> queue;
        for (Index a = m / 2 - 1; a <= m / 2 && queue.empty(); ++a)
            for (Index b = m / 2 - 1; b <= m / 2 && queue.empty(); ++b)
                for (Index c = m / 2 - 1; c <= m / 2 && queue.empty(); ++c)
                    if (isFree(at(a, b, c))) queue.push_back({a, b, c});
        if (queue.empty()) {
            // A wedged rattler's free region can be thinner than a voxel: the coarser grid sees
            // none of it. Its volume is then at most what the last finer grid held (a thin sheet:
            // tiny, and far below the scale of the other terms).
            if (seeded) return lastVolume;
            // A rattler whose contacts opened at the minimum can sit within a voxel of a wall on
            // both sides: look closer (the loop doubles it back to a quarter).
            half /= 8.0;
            continue;
        }
        seeded = true;
        std::vector<char> state(static_cast<std::size_t>(m * m * m), 0); // 0 unseen, 1 free, 2 blocked
        const auto id = [&](Index a, Index b, Index c) { return static_cast<std::size_t>((a * m + b) * m + c); };
        Index free = 0;
        bool touchesFace = false;
        while (!queue.empty()) {
            const auto [a, b, c] = queue.front();
            queue.pop_front();
            char& s = state[id(a, b, c)];
            if (s != 0) continue;
            s = isFree(at(a, b, c)) ? 1 : 2;
            if (s == 2) continue;
            ++free;
            if (a == 0 || b == 0 || c == 0 || a == m - 1 || b == m - 1 || c == m - 1) touchesFace = true;
            const Index step[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
            for (const auto& d : step) {
                const Index na = a + d[0], nb = b + d[1], nc = c + d[2];
                if (na < 0 || nb < 0 || nc < 0 || na >= m || nb >= m || nc >= m) continue;
                if (state[id(na, nb, nc)] == 0) queue.push_back({na, nb, nc});
            }
        }
        lastVolume = static_cast<double>(free) * voxel * voxel * voxel;
        if (touchesFace) continue;
        if (refined) return lastVolume;
        // Once: again on the cube that just holds the region, for the full resolution on it.
        double extent = 0.0;
        for (Index a = 0; a < m; ++a)
            for (Index b = 0; b < m; ++b)
                for (Index c = 0; c < m; ++c)
                    if (state[id(a, b, c)] == 1) extent = std::max(extent, at(a, b, c).cwiseAbs().maxCoeff());
        refined = true;
        half = 0.5 * (extent + voxel); // the loop doubles it back to extent + voxel
    }
    return std::nan(""); // a "cage" as large as the box: not caged
}

} // namespace

std::string toString(BasinKind kind)
{
    switch (kind) {
    case BasinKind::Minimum: return "minimum";
    case BasinKind::Saddle: return "saddle";
    case BasinKind::Floppy: return "floppy";
    case BasinKind::Empty: return "empty";
    }
    return "?";
}

Mat3 landscapePressureTensor(const Landscape& landscape, double volume)
{
    Mat3 p = Mat3::Zero();
    for (const LandscapeContact& c : landscape.contacts) p += (-c.firstDerivative * c.distance) * c.normal * c.normal.transpose();
    return p / volume;
}

Mat3 elasticPressureTensor(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box, double skin)
{
    neighbor::NeighborList list(skin);
    list.build(particles, box);
    Landscape l;
    evaluateLandscape(hertz, particles, box, list, 0.0, l);
    return landscapePressureTensor(l, box.volume());
}

BasinHarmonics analyseBasin(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box, const BasinParams& params)
{
    Landscape l;
    if (params.allImages) {
        evaluateLandscapeAllImages(hertz, particles, box, 0.0, l);
    } else {
        neighbor::NeighborList list(params.skin);
        list.build(particles, box);
        evaluateLandscape(hertz, particles, box, list, 0.0, l);
    }
    BasinHarmonics out;
    out.energy = l.energy;
    out.pressureTensor = landscapePressureTensor(l, box.volume());
    const Index n = particles.size();
    const std::vector<bool> backbone = findBackbone(l, n);
    out.inBackbone = backbone;
    std::vector<Index> slot(static_cast<std::size_t>(n), -1);
    for (Index p = 0; p < n; ++p)
        if (backbone[static_cast<std::size_t>(p)]) slot[static_cast<std::size_t>(p)] = out.backbone++;
    out.rattlers = n - out.backbone;
    if (out.backbone == 0) return out;

    // The backbone Hessian: contacts between backbone spheres only.
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 * out.backbone, 3 * out.backbone);
    for (const LandscapeContact& c : l.contacts) {
        const Index i = slot[static_cast<std::size_t>(c.i)], j = slot[static_cast<std::size_t>(c.j)];
        if (i < 0 || j < 0) continue;
        const Mat3 k = c.stiffness();
        h.block<3, 3>(3 * i, 3 * i) += k;
        h.block<3, 3>(3 * j, 3 * j) += k;
        h.block<3, 3>(3 * i, 3 * j) -= k;
        h.block<3, 3>(3 * j, 3 * i) -= k;
    }
    const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h, Eigen::EigenvaluesOnly).eigenvalues();
    const double largest = lambda.maxCoeff();
    Index zero = 0, positive = 0;
    double smallest = largest;
    for (Index k = 0; k < lambda.size(); ++k) {
        const double v = lambda(k);
        if (v < -params.negativeTolerance * largest) {
            ++out.negativeModes;
        } else if (std::abs(v) <= params.zeroModeTolerance * largest) {
            ++zero;
        } else {
            ++positive;
            out.logPseudoDeterminant += std::log(v);
            smallest = std::min(smallest, v);
        }
    }
    out.modes = positive;
    out.extraZeroModes = std::max<Index>(0, zero - 3);
    out.softestRatio = smallest / largest;
    if (out.negativeModes > 0) {
        out.kind = BasinKind::Saddle;
        return out;
    }
    if (out.extraZeroModes > 0 || zero < 3) {
        out.kind = BasinKind::Floppy;
        return out;
    }
    // An even count per axis, so that 8 voxels surround the centre.
    const Index samplesPerAxis = 2 * std::max<Index>(4, static_cast<Index>(std::lround(0.5 * std::cbrt(static_cast<double>(params.cageVoxels)))));
    for (Index p = 0; p < n; ++p) {
        if (backbone[static_cast<std::size_t>(p)]) continue;
        const double v = cageVolume(particles, box, backbone, p, samplesPerAxis);
        if (!(v > 0.0)) {
            out.kind = BasinKind::Floppy; // pressed by its contacts or not caged: not a free rattler
            return out;
        }
        out.logCageVolume += std::log(v);
    }
    out.kind = BasinKind::Minimum;
    return out;
}

double logHarmonicBasin(const BasinHarmonics& basin, double temperature)
{
    return 0.5 * static_cast<double>(basin.modes) * std::log(2.0 * M_PI * temperature) - 0.5 * basin.logPseudoDeterminant + basin.logCageVolume;
}

} // namespace core::edwards
