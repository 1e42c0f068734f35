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

void Box::wrap(Vec3& r, Vec3i& image) const
{
    if ((r.array() >= 0.0).all() && (r.array() < length_.array()).all()) return; // nearly always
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

} // namespace core
