// SPDX-License-Identifier: MIT
/// Box: periodic geometry with a Lees–Edwards offset.
#include "core/box.hpp"

#include <cmath>
#include <sstream>

namespace core {

Box::Box(const Vec3& length) : length_(length)
{
    for (int a = 0; a < 3; ++a) {
        if (!(length[a] > 0.0) || !std::isfinite(length[a])) {
            std::ostringstream msg;
            msg << "box length along axis " << a << " is " << length[a] << "; it must be > 0";
            throw InputError(msg.str());
        }
    }
    inverseLength_ = length_.cwiseInverse();
    halfLength_ = 0.5 * length_;
}

void Box::addStrain(double strainIncrement)
{
    strain_ += strainIncrement;
    // The offset is advanced by its own increment and folded every time, so that its precision
    // does not degrade as the cumulative strain grows (a strain of 1e7 leaves it exact to ulp(L_x)).
    offset_ = std::fmod(offset_ + strainIncrement * length_.y(), length_.x());
    if (offset_ < 0.0) offset_ += length_.x();
    if (offset_ >= length_.x()) offset_ -= length_.x();
}

void Box::setStrain(double strain)
{
    strain_ = strain;
    offset_ = std::fmod(strain * length_.y(), length_.x());
    if (offset_ < 0.0) offset_ += length_.x();
    if (offset_ >= length_.x()) offset_ -= length_.x();
}

void Box::scale(double factor)
{
    length_ *= factor;
    inverseLength_ = length_.cwiseInverse();
    halfLength_ = 0.5 * length_;
    offset_ *= factor;
}

void Box::wrapOutside(Vec3& r, Vec3i& image) const
{
    // y first: crossing the top (bottom) face moves the particle into the image cell below
    // (above), which is displaced by −offset (+offset) along x.
    const double ny = std::floor(r.y() * inverseLength_.y());
    if (ny != 0.0) {
        r.y() -= ny * length_.y();
        r.x() -= ny * offset_;
        image.y() += static_cast<int>(ny);
    }
    for (int a : {kFlowAxis, kVorticityAxis}) {
        const double n = std::floor(r[a] * inverseLength_[a]);
        if (n != 0.0) {
            r[a] -= n * length_[a];
            image[a] += static_cast<int>(n);
        }
    }
    // Round-off can leave r == L after the subtraction; fold it to 0 to keep [0, L).
    for (int a = 0; a < 3; ++a) {
        if (r[a] >= length_[a]) r[a] -= length_[a];
        if (r[a] < 0.0) r[a] = 0.0;
    }
}

void Box::imageSeparations(const Vec3& ri, const Vec3& rj, double range, std::vector<PairImage>& out) const
{
    out.clear();
    const Vec3 d0 = ri - rj;
    const double rangeSquared = range * range;
    // Cell rows n_y whose |d_y| < range; in each, the x shift n_y·offset moves the x window.
    const int nyLow = static_cast<int>(std::ceil((d0.y() - range) / length_.y()));
    const int nyHigh = static_cast<int>(std::floor((d0.y() + range) / length_.y()));
    const int nzLow = static_cast<int>(std::ceil((d0.z() - range) / length_.z()));
    const int nzHigh = static_cast<int>(std::floor((d0.z() + range) / length_.z()));
    for (int ny = nyLow; ny <= nyHigh; ++ny) {
        const double dy = d0.y() - ny * length_.y();
        const double dx0 = d0.x() - ny * offset_;
        const int nxLow = static_cast<int>(std::ceil((dx0 - range) / length_.x()));
        const int nxHigh = static_cast<int>(std::floor((dx0 + range) / length_.x()));
        for (int nx = nxLow; nx <= nxHigh; ++nx)
            for (int nz = nzLow; nz <= nzHigh; ++nz) {
                const Vec3 d(dx0 - nx * length_.x(), dy, d0.z() - nz * length_.z());
                const double squared = d.squaredNorm();
                if (squared >= rangeSquared || squared == 0.0) continue;
                out.push_back({d, ny});
            }
    }
}

} // namespace core
