// SPDX-License-Identifier: MIT
/// The Edwards landscape against central finite differences: ∇E, ∇E_J, ∇U, ∇²E and the Hessian,
/// with contacts across periodic and Lees–Edwards images and one contact just forming.
#include "core/edwards/edwards_sampler.hpp"
#include "core/edwards/jammed_energy.hpp"

#include "edwards_fixtures.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using core::Index;
using core::edwards::Landscape;

namespace {

constexpr double kJammedCoefficient = 2.5e-7; // c_J [m/N], ~1/k_n of these contacts

struct Fixture {
    test::EdwardsCluster cluster = test::edwardsCluster();
    core::neighbor::NeighborList neighbors{10e-6};
    Fixture() { neighbors.build(cluster.particles, cluster.box); }

    Landscape at(const Eigen::Matrix3Xd& position)
    {
        core::ParticleSystem p = cluster.particles;
        p.position = position;
        Landscape out;
        core::edwards::evaluateLandscape(cluster.hertz, p, cluster.box, neighbors, kJammedCoefficient, out);
        return out;
    }
};

/// Central difference of a scalar function of the positions along every coordinate.
Eigen::Matrix3Xd centralGradient(const Eigen::Matrix3Xd& x, double h, const std::function<double(const Eigen::Matrix3Xd&)>& f)
{
    Eigen::Matrix3Xd g(3, x.cols());
    for (Index p = 0; p < x.cols(); ++p)
        for (int a = 0; a < 3; ++a) {
            Eigen::Matrix3Xd plus = x, minus = x;
            plus(a, p) += h;
            minus(a, p) -= h;
            g(a, p) = (f(plus) - f(minus)) / (2.0 * h);
        }
    return g;
}

// h = 1e-12 m: 1e-3 of the onset overlap (its truncation error (h/δ)² ~ 1e-6 of that contact's
// term) and 2e-7 of the typical overlap ~5e-6 m; the roundoff ε|f|/h stays ~1e-8 of |g|.
constexpr double kStep = 1e-12;
// Relative to the largest component of the gradient: the FD error budget above is ≲ 1e-7.
constexpr double kTolerance = 1e-6;

} // namespace

TEST(JammedEnergy, ClusterHasContactsAcrossImagesAndOneJustForming)
{
    Fixture f;
    const Landscape l = f.at(f.cluster.particles.position);
    ASSERT_GE(l.contacts.size(), 9u);
    int crossing = 0;
    bool onset = false;
    for (const auto& c : l.contacts) {
        const core::Vec3 raw = f.cluster.particles.position.col(c.i) - f.cluster.particles.position.col(c.j);
        if ((raw - c.distance * c.normal).norm() > 1e-9) ++crossing;
        if (std::abs(c.distance - (f.cluster.particles.radius[c.i] + f.cluster.particles.radius[c.j]) + f.cluster.onsetOverlap) < 1e-15)
            onset = true;
    }
    EXPECT_GE(crossing, 5) << "most contacts must cross a periodic face";
    EXPECT_TRUE(onset);
}

TEST(JammedEnergy, ForceIsMinusGradientOfEnergy)
{
    Fixture f;
    const Eigen::Matrix3Xd x = f.cluster.particles.position;
    const Landscape l = f.at(x);
    const Eigen::Matrix3Xd fd = centralGradient(x, kStep, [&](const Eigen::Matrix3Xd& y) { return f.at(y).energy; });
    EXPECT_LE((fd + l.force).cwiseAbs().maxCoeff(), kTolerance * l.force.cwiseAbs().maxCoeff());
    EXPECT_LE(l.force.rowwise().sum().norm(), 1e-12 * l.force.cwiseAbs().maxCoeff()); // Newton III
}

TEST(JammedEnergy, JammedGradientMatchesFiniteDifferences)
{
    Fixture f;
    const Eigen::Matrix3Xd x = f.cluster.particles.position;
    const Landscape l = f.at(x);
    EXPECT_NEAR(l.jammedEnergy, kJammedCoefficient * l.force.squaredNorm(), 1e-14 * l.jammedEnergy);
    const Eigen::Matrix3Xd fd = centralGradient(x, kStep, [&](const Eigen::Matrix3Xd& y) { return f.at(y).jammedEnergy; });
    const double scale = l.jammedGradient.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LE((fd - l.jammedGradient).cwiseAbs().maxCoeff(), kTolerance * scale)
        << "analytic\n" << l.jammedGradient << "\nfinite difference\n" << fd;
    // The onset sphere's own E_J gradient comes only from its δ→0 contact: checked separately
    // against its (small) own scale, so an error there cannot hide below the cluster's scale.
    const double onsetScale = l.jammedGradient.col(6).cwiseAbs().maxCoeff();
    ASSERT_GT(onsetScale, 0.0);
    EXPECT_LE((fd.col(6) - l.jammedGradient.col(6)).cwiseAbs().maxCoeff(), 1e-4 * onsetScale);
}

TEST(JammedEnergy, SamplerForceIsMinusGradientOfU)
{
    Fixture f;
    const double tStar = 1e-11, tAux = 1e-12; // a = 0.1: both terms of U matter here
    core::edwards::SamplerParams params;
    params.jammedCoefficient = kJammedCoefficient;
    core::edwards::EdwardsSampler sampler(f.cluster.particles, f.cluster.box, f.cluster.hertz, params, tStar, tAux);
    const double a = tAux / tStar;
    const Eigen::Matrix3Xd x = sampler.particles().position;
    const auto u = [&](const Eigen::Matrix3Xd& y) {
        const Landscape l = f.at(y);
        return a * l.energy + l.jammedEnergy;
    };
    const Eigen::Matrix3Xd fd = centralGradient(x, kStep, u);
    const Eigen::Matrix3Xd& force = sampler.particles().force;
    EXPECT_LE((fd + force).cwiseAbs().maxCoeff(), kTolerance * force.cwiseAbs().maxCoeff());
    EXPECT_NEAR(sampler.potential(), u(x), 1e-13 * std::abs(u(x)));
    // The E term must not be negligible in this check (else a wrong a would pass).
    EXPECT_GT(a * f.at(x).force.cwiseAbs().maxCoeff(), 0.01 * force.cwiseAbs().maxCoeff());
}

TEST(JammedEnergy, LaplacianAndHessianMatchFiniteDifferencesOfTheForce)
{
    Fixture f;
    const Eigen::Matrix3Xd x = f.cluster.particles.position;
    const Landscape l = f.at(x);
    const Index n = x.cols();
    const Eigen::MatrixXd h = core::edwards::hessianOfEnergy(l, n);
    Eigen::MatrixXd fd(3 * n, 3 * n);
    for (Index p = 0; p < n; ++p)
        for (int a = 0; a < 3; ++a) {
            Eigen::Matrix3Xd plus = x, minus = x;
            plus(a, p) += kStep;
            minus(a, p) -= kStep;
            const Eigen::Matrix3Xd df = (f.at(plus).force - f.at(minus).force) / (2.0 * kStep);
            fd.col(3 * p + a) = -Eigen::Map<const Eigen::VectorXd>(df.data(), 3 * n);
        }
    const double scale = h.cwiseAbs().maxCoeff();
    EXPECT_LE((fd - h).cwiseAbs().maxCoeff(), kTolerance * scale);
    EXPECT_NEAR(l.laplacian, fd.trace(), kTolerance * std::abs(l.laplacian));
    EXPECT_NEAR(l.laplacian, h.trace(), 1e-12 * std::abs(l.laplacian));
    // H v from the contacts equals the dense product.
    Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Random(3, n), hv;
    core::edwards::hessianTimes(l, v, hv);
    const Eigen::VectorXd dense = h * Eigen::Map<const Eigen::VectorXd>(v.data(), 3 * n);
    EXPECT_LE((Eigen::Map<const Eigen::VectorXd>(hv.data(), 3 * n) - dense).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(JammedEnergy, MaxFrequencyMatchesDenseEigenvalue)
{
    Fixture f;
    const Landscape l = f.at(f.cluster.particles.position);
    const Index n = f.cluster.particles.size();
    const Eigen::MatrixXd h = core::edwards::hessianOfEnergy(l, n);
    const double a = 1e-3;
    Eigen::VectorXd invSqrtM(3 * n);
    for (Index p = 0; p < n; ++p) invSqrtM.segment<3>(3 * p).setConstant(1.0 / std::sqrt(f.cluster.particles.mass[p]));
    const Eigen::MatrixXd d = invSqrtM.asDiagonal() * (a * h + 2.0 * kJammedCoefficient * h * h) * invSqrtM.asDiagonal();
    const double exact = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d).eigenvalues().maxCoeff());
    const double power = core::edwards::maxAngularFrequency(l, f.cluster.particles, a, kJammedCoefficient, 200);
    // Power iteration approaches from below; 200 iterations on 21 modes converge to < 1%.
    EXPECT_LE(power, exact * (1.0 + 1e-12));
    EXPECT_GE(power, 0.99 * exact);
}
