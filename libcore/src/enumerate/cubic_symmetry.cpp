// SPDX-License-Identifier: MIT
/// Cubic point group, alignment of periodic configurations and symmetry numbers.
#include "core/enumerate/cubic_symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace core::enumerate {

const std::array<Mat3, 48>& cubicPointGroup()
{
    static const std::array<Mat3, 48> group = [] {
        std::array<Mat3, 48> g;
        std::array<int, 3> axes{0, 1, 2};
        int k = 0;
        do {
            for (int signs = 0; signs < 8; ++signs) {
                Mat3 m = Mat3::Zero();
                for (int row = 0; row < 3; ++row) m(row, axes[static_cast<std::size_t>(row)]) = (signs >> row & 1) ? -1.0 : 1.0;
                g[static_cast<std::size_t>(k++)] = m;
            }
        } while (std::next_permutation(axes.begin(), axes.end()));
        return g;
    }();
    return group;
}

namespace {

void requireCubicUnsheared(const Box& box)
{
    const Vec3& l = box.length();
    if (box.offset() != 0.0 || l.x() != l.y() || l.y() != l.z()) {
        std::ostringstream msg;
        msg << "cubic symmetry: the box must be cubic and unsheared (lengths " << l.transpose() << " m, offset "
            << box.offset() << " m)";
        throw InputError(msg.str());
    }
}

/// Minimum-image distance of two unwrapped points (through Box, which owns the images).
double periodicDistance(const Box& box, Vec3 r, Vec3 s)
{
    Vec3i image = Vec3i::Zero();
    box.wrap(r, image);
    box.wrap(s, image);
    return box.separation(r, s).dr.norm();
}

/// Greedy match of a onto the transformed b (each sphere of a to the nearest unused sphere of b
/// of its species within the tolerance).
std::optional<Alignment> matchUnder(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& gb, const Eigen::VectorXi& species,
                                    const Box& box, const Vec3& t, double tolerance)
{
    const Index n = a.cols();
    Alignment out;
    out.translation = t;
    out.permutation = Eigen::VectorXi::Constant(n, -1);
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    for (Index p = 0; p < n; ++p) {
        Index best = -1;
        double bestDistance = tolerance;
        for (Index q = 0; q < n; ++q) {
            if (used[static_cast<std::size_t>(q)] || species(q) != species(p)) continue;
            const double d = periodicDistance(box, a.col(p), gb.col(q) + t);
            if (d < bestDistance) {
                bestDistance = d;
                best = q;
            }
        }
        if (best < 0) return std::nullopt;
        used[static_cast<std::size_t>(best)] = true;
        out.permutation(p) = static_cast<int>(best);
        out.maxDeviation = std::max(out.maxDeviation, bestDistance);
    }
    return out;
}

} // namespace

std::optional<Alignment> align(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, const Eigen::VectorXi& species,
                               const Box& box, double tolerance)
{
    requireCubicUnsheared(box);
    const auto& group = cubicPointGroup();
    for (int op = 0; op < 48; ++op) {
        const Eigen::Matrix3Xd gb = group[static_cast<std::size_t>(op)] * b;
        for (Index k = 0; k < b.cols(); ++k) {
            if (species(k) != species(0)) continue;
            auto m = matchUnder(a, gb, species, box, a.col(0) - gb.col(k), tolerance);
            if (m) {
                m->operation = op;
                return m;
            }
        }
    }
    return std::nullopt;
}

Index symmetryNumber(const Eigen::Matrix3Xd& x, const Eigen::VectorXi& species, const Box& box, double tolerance)
{
    requireCubicUnsheared(box);
    const auto& group = cubicPointGroup();
    Index count = 0;
    // Each (g, k) that matches is one stabiliser element: the translation is fixed by k, and the
    // permutation by the match (centres are distinct).
    for (int op = 0; op < 48; ++op) {
        const Eigen::Matrix3Xd gx = group[static_cast<std::size_t>(op)] * x;
        for (Index k = 0; k < x.cols(); ++k)
            if (species(k) == species(0) && matchUnder(x, gx, species, box, x.col(0) - gx.col(k), tolerance)) ++count;
    }
    return count;
}

} // namespace core::enumerate
