// SPDX-License-Identifier: MIT
/// NeighborList: cell-list build with Lees–Edwards-shifted rows, and the skin test.
#include "core/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace core::neighbor {

NeighborList::NeighborList(double skin) : skin_(skin)
{
    if (!(skin > 0.0) || !std::isfinite(skin)) {
        std::ostringstream msg;
        msg << "neighbour skin is " << skin << "; it must be a finite length > 0";
        throw InputError(msg.str());
    }
}

void NeighborList::build(const ParticleSystem& particles, const Box& box)
{
    maxRadius_ = particles.size() > 0 ? particles.radius.maxCoeff() : 0.0;
    const double range = 2.0 * maxRadius_ + skin_;
    const Vec3& L = box.length();
    if (range >= 0.5 * L.minCoeff()) {
        std::ostringstream msg;
        msg << "box too small: the largest contact range plus skin (" << range
            << " m) must be below half the smallest box length (" << 0.5 * L.minCoeff()
            << " m); use more particles or a smaller neighbour skin";
        throw InputError(msg.str());
    }
    Vec3i cells;
    for (int a = 0; a < 3; ++a) cells[a] = static_cast<int>(std::min(std::floor(L[a] / range), 1024.0));
    // Cells wider than the range are still correct; in a dilute system cap their number at about
    // 2N so that the list costs O(N) memory, not O(V/range³).
    const double maxCells = std::max(27.0, 2.0 * static_cast<double>(particles.size()));
    while (static_cast<double>(cells.x()) * cells.y() * cells.z() > maxCells && cells.maxCoeff() > 3) {
        int widest = 0;
        for (int a = 1; a < 3; ++a)
            if (cells[a] > cells[widest]) widest = a;
        cells[widest] = std::max(3, cells[widest] * 3 / 4);
    }
    pairs_.clear();
    if (cells.minCoeff() < 3)
        buildAllPairs(particles, box);
    else
        buildFromCells(particles, box, cells);
    computeConstants(particles);
    referencePosition_ = particles.position;
    referenceStrain_ = box.strain();
    ++builds_;
}

void NeighborList::restore(const State& state, const ParticleSystem& particles)
{
    pairs_ = state.pairs;
    referencePosition_ = state.referencePosition;
    referenceStrain_ = state.referenceStrain;
    maxRadius_ = state.maxRadius;
    builds_ = state.builds;
    computeConstants(particles);
}

void NeighborList::computeConstants(const ParticleSystem& particles)
{
    constants_.resize(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const Index i = pairs_[k].i;
        const Index j = pairs_[k].j;
        const double sum = particles.radius[i] + particles.radius[j];
        const double massSum = particles.mass[i] + particles.mass[j];
        constants_[k] = {sum, 1.0 / sum, particles.radius[i] * particles.radius[j] / sum,
                         particles.mass[i] * particles.mass[j] / massSum,
                         massSum / (particles.mass[i] * particles.mass[j])};
    }
}

void NeighborList::buildAllPairs(const ParticleSystem& particles, const Box& box)
{
    const Index n = particles.size();
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
            const double reach = particles.radius[i] + particles.radius[j] + skin_;
            const PairImage image = box.separation(particles.position.col(i), particles.position.col(j));
            if (image.dr.squaredNorm() < reach * reach)
                pairs_.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
        }
    }
}

void NeighborList::buildFromCells(const ParticleSystem& particles, const Box& box, const Vec3i& cells)
{
    const Index n = particles.size();
    const Vec3& L = box.length();
    const Vec3 cellWidth = L.cwiseQuotient(cells.cast<double>());
    const auto cellIndex = [&](int cx, int cy, int cz) { return (cz * cells.y() + cy) * cells.x() + cx; };
    const int nCells = cells.prod();

    // Counting sort of the particles into cells.
    cellOf_.resize(static_cast<std::size_t>(n));
    cellStart_.assign(static_cast<std::size_t>(nCells) + 1, 0);
    for (Index p = 0; p < n; ++p) {
        const Vec3 r = particles.position.col(p);
        int c[3];
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(static_cast<int>(r[a] / cellWidth[a]), 0, cells[a] - 1);
        cellOf_[static_cast<std::size_t>(p)] = cellIndex(c[0], c[1], c[2]);
        ++cellStart_[static_cast<std::size_t>(cellOf_[static_cast<std::size_t>(p)]) + 1];
    }
    for (int c = 0; c < nCells; ++c) cellStart_[static_cast<std::size_t>(c) + 1] += cellStart_[static_cast<std::size_t>(c)];
    cellParticles_.resize(static_cast<std::size_t>(n));
    std::vector<std::int32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (Index p = 0; p < n; ++p)
        cellParticles_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cellOf_[static_cast<std::size_t>(p)])]++)] =
            static_cast<std::int32_t>(p);

    // Every cell is visited at most once per particle (rows dy and layers dz are distinct with ≥ 3
    // cells per axis; the x window is cut to one period), so no candidate appears twice, and only
    // the pairs within reach (≈ 8 per particle, against ≈ 40 candidates) need sorting. The image of
    // a candidate is the one its cell stands for (range < L/2: the only one within reach), so the
    // separation needs no minimum-image folding; a window cut to one period (fewer than 4 cells
    // along x) leaves the x image open, and there the minimum image is taken.
    const double range = 2.0 * maxRadius_ + skin_;
    const auto floorDiv = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
    std::vector<std::int32_t> neighbours;
    for (Index i = 0; i < n; ++i) {
        const Vec3 ri = particles.position.col(i);
        const double radiusI = particles.radius[i];
        const int cy = std::clamp(static_cast<int>(ri.y() / cellWidth.y()), 0, cells.y() - 1);
        const int cz = std::clamp(static_cast<int>(ri.z() / cellWidth.z()), 0, cells.z() - 1);
        neighbours.clear();
        for (int dy = -1; dy <= 1; ++dy) {
            int jy = cy + dy;
            // A row beyond a y face holds images displaced by ±offset along x: search around
            // x_i ∓ offset in that row (the image of j below sits at x_j − offset).
            double shift = 0.0, imageY = 0.0;
            if (jy < 0) {
                jy += cells.y();
                shift = box.offset();
                imageY = -L.y();
            } else if (jy >= cells.y()) {
                jy -= cells.y();
                shift = -box.offset();
                imageY = L.y();
            }
            const double x = ri.x() + shift;
            int xFirst = static_cast<int>(std::floor((x - range) / cellWidth.x()));
            int xLast = static_cast<int>(std::floor((x + range) / cellWidth.x()));
            const bool wholeRow = xLast - xFirst + 1 >= cells.x();
            if (wholeRow) {
                xFirst = 0;
                xLast = cells.x() - 1;
            }
            for (int dz = -1; dz <= 1; ++dz) {
                const int jz = (cz + dz + cells.z()) % cells.z();
                const double imageZ = floorDiv(cz + dz, cells.z()) * L.z();
                for (int jxRaw = xFirst; jxRaw <= xLast; ++jxRaw) {
                    const int wrapsX = floorDiv(jxRaw, cells.x());
                    const int jx = jxRaw - wrapsX * cells.x();
                    const int c = cellIndex(jx, jy, jz);
                    // image of j = r_j + (n_x L_x − shift, ±L_y, n_z L_z)
                    const Vec3 image(wrapsX * L.x() - shift, imageY, imageZ);
                    // The cell's particles are in ascending order: walk down to the first j ≤ i.
                    for (int k = cellStart_[static_cast<std::size_t>(c) + 1] - 1; k >= cellStart_[static_cast<std::size_t>(c)]; --k) {
                        const std::int32_t j = cellParticles_[static_cast<std::size_t>(k)];
                        if (j <= i) break;
                        const double reach = radiusI + particles.radius[j] + skin_;
                        const Vec3 d = wholeRow ? box.separation(ri, particles.position.col(j)).dr
                                                : Vec3(ri - particles.position.col(j) - image);
                        if (d.squaredNorm() < reach * reach) neighbours.push_back(j);
                    }
                }
            }
        }
        std::sort(neighbours.begin(), neighbours.end());
        for (const std::int32_t j : neighbours) pairs_.push_back({static_cast<std::int32_t>(i), j});
    }
}

bool NeighborList::needsRebuild(const ParticleSystem& particles, const Box& box) const
{
    if (builds_ == 0 || referencePosition_.cols() != particles.size()) return true;
    const double strainSinceBuild = box.strain() - referenceStrain_;
    const double affineReach = std::abs(strainSinceBuild) * (2.0 * maxRadius_ + 3.0 * skin_);
    if (affineReach >= skin_) return true;
    // Non-affine displacement D_i = Δr_i − Δγ y_ref x̂. The minimum image of (r − r_ref) uses the
    // current offset; for a particle that crossed a y face this adds exactly the offset drift since
    // the crossing, which is the affine motion it had in the image frame (error O(Δγ |Δy|)).
    const double allowed = 0.5 * (skin_ - affineReach);
    const double allowedSquared = allowed * allowed;
    for (Index p = 0; p < particles.size(); ++p) {
        Vec3 d = box.separation(particles.position.col(p), referencePosition_.col(p)).dr;
        d.x() -= strainSinceBuild * referencePosition_(1, p);
        if (d.squaredNorm() > allowedSquared) return true;
    }
    return false;
}

} // namespace core::neighbor
