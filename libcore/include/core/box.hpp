// SPDX-License-Identifier: MIT
/// Orthorhombic periodic box with Lees–Edwards sliding images (flow x, gradient y, vorticity z).
#pragma once

#include "core/types.hpp"

#include <vector>

namespace core {

/// Minimum-image separation of a pair and the number of y-images crossed to reach it.
struct PairImage {
    Vec3 dr;        ///< r_i − image(r_j) [m]
    int yCrossings; ///< n_y: image of j used is r_j + n_y·(offset, L_y, 0)
};

/// Periodic box with a Lees–Edwards offset (sliding brick, physics.md §4.1).
///
/// The image of the cell above (y + L_y) is shifted along x by the offset Δx_LE = γ L_y, where γ
/// is the cumulative strain. The offset is kept in [0, L_x) so that an unbounded strain costs no
/// precision; the cumulative strain is tracked separately and never folded.
/// Velocities handed to this class are peculiar velocities c = v − γ̇ y x̂ (SLLOD convention).
/// @pre every interaction range (cut-off + skin) < min(length)/2
class Box {
public:
    /// @param length edge lengths (L_x, L_y, L_z) [m], all > 0
    explicit Box(const Vec3& length);

    const Vec3& length() const { return length_; }
    double volume() const { return length_.prod(); }
    /// Lees–Edwards offset of the image above, in [0, L_x) [m].
    double offset() const { return offset_; }
    /// Cumulative shear strain γ since the box was made (unfolded, dimensionless).
    double strain() const { return strain_; }

    /// Advances the shear by a strain increment dγ = γ̇ dt (may be negative).
    void addStrain(double strainIncrement);
    /// Sets the cumulative strain (and hence the offset) directly, e.g. when reading a file.
    void setStrain(double strain);
    /// Restores a saved strain and offset exactly (checkpoints: the offset was folded step by
    /// step and differs from fmod(strain·L_y, L_x) in its last bits).
    void restore(double strain, double offset)
    {
        strain_ = strain;
        offset_ = offset;
    }

    /// Rescales all edges by `factor` (isotropic compression/expansion). The offset scales with
    /// L_x and L_y consistently.
    void scale(double factor);

    /// Minimum-image separation r_i − image(r_j), with the Lees–Edwards x shift applied for the
    /// y-images crossed (physics.md §4.1, steps 1–5).
    /// @pre r_i and r_j lie in the box, [0, L) per axis (the integrator wraps every step); then
    ///      each component of r_i − r_j is within (−L, L) and one comparison per face replaces
    ///      the rounding calls of the general formula (they were 5% of a step).
    PairImage separation(const Vec3& ri, const Vec3& rj) const
    {
        Vec3 d = ri - rj;
        int ny = 0;
        if (d.y() > halfLength_.y()) {
            ny = 1;
            d.y() -= length_.y();
            d.x() -= offset_;
        } else if (d.y() < -halfLength_.y()) {
            ny = -1;
            d.y() += length_.y();
            d.x() += offset_;
        }
        // After the offset shift d_x is within (−2L_x, 2L_x): at most two folds.
        while (d.x() > halfLength_.x()) d.x() -= length_.x();
        while (d.x() < -halfLength_.x()) d.x() += length_.x();
        if (d.z() > halfLength_.z())
            d.z() -= length_.z();
        else if (d.z() < -halfLength_.z())
            d.z() += length_.z();
        return {d, ny};
    }

    /// Every image separation r_i − image(r_j) shorter than `range`, Lees–Edwards aware: the
    /// image of j in the cell (n_x, n_y, n_z) is r_j + n_y·(offset, L_y, 0) + n_x L_x x̂ + n_z L_z ẑ.
    /// Unlike separation() this needs no range < L/2: in a box smaller than twice the contact
    /// range a pair touches through several images at once and each is one entry (appended to
    /// `out`, which is cleared first). For i = j the zero separation is left out (self-images
    /// at non-zero lattice vectors are included). r_i, r_j need not be wrapped.
    /// @param range > 0 [m]
    void imageSeparations(const Vec3& ri, const Vec3& rj, double range, std::vector<PairImage>& out) const;

    /// Relative peculiar velocity of i and the image of j that `image` describes.
    /// The image of j in the cell n_y above moves faster by n_y γ̇ L_y; in the peculiar frame this
    /// is the affine difference γ̇ (y_i − y_j^image) = γ̇ dr_y (physics.md §4.1).
    Vec3 relativeVelocity(const Vec3& ci, const Vec3& cj, const PairImage& image,
                          double shearRate) const
    {
        Vec3 dv = ci - cj;
        dv.x() += shearRate * image.dr.y();
        return dv;
    }

    /// Streaming (affine) velocity u(y) = γ̇ y x̂ at height y [m/s]; y measured from the bottom
    /// face, as LAMMPS's compute temp/deform does.
    Vec3 streamingVelocity(double y, double shearRate) const { return {shearRate * y, 0.0, 0.0}; }

    /// Wraps r into [0, L) in every axis. Crossing a y face shifts x by the offset. Peculiar
    /// velocities need no correction. `image` counts the periodic images crossed (y and z exactly;
    /// x includes the offset crossings only through the subsequent x wrap).
    /// Inline for the common case, a particle still inside (a call per particle per step was 5%
    /// of a frictionless step).
    void wrap(Vec3& r, Vec3i& image) const
    {
        if ((r.array() >= 0.0).all() && (r.array() < length_.array()).all()) return; // nearly always
        wrapOutside(r, image);
    }

private:
    void wrapOutside(Vec3& r, Vec3i& image) const;

    Vec3 length_;
    Vec3 halfLength_;
    Vec3 inverseLength_;
    double offset_ = 0.0;
    double strain_ = 0.0;
};

} // namespace core
