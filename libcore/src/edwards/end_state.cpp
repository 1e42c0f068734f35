// SPDX-License-Identifier: MIT
/// Classification of a state of the Edwards landscape (see the header).
#include "core/edwards/end_state.hpp"

#include "core/edwards/jammed_energy.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/neighbor/neighbor_list.hpp"
#include "core/observe/thermo.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <memory>

namespace core::edwards {

std::string toString(EndStateKind kind)
{
    switch (kind) {
    case EndStateKind::Minimum: return "minimum";
    case EndStateKind::Saddle: return "saddle";
    case EndStateKind::QuasiStationary: return "quasi-stationary";
    case EndStateKind::NearStationary: return "near-stationary";
    case EndStateKind::Unresolved: return "unresolved";
    }
    return "unresolved";
}

namespace {

/// The landscape of `particles` at the flat coordinates x, with a list owned by the caller.
struct LandscapeAt {
    contact::Hertz hertz;
    ParticleSystem particles;
    Box box;
    neighbor::NeighborList list;
    double jammedCoefficient;
    bool allImages = false;

    const Landscape& operator()(const Eigen::VectorXd& x, Landscape& l)
    {
        particles.position = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, particles.size());
        integrate::wrapAll(particles, box);
        if (allImages) {
            evaluateLandscapeAllImages(hertz, particles, box, jammedCoefficient, l);
            return l;
        }
        if (list.builds() == 0 || list.needsRebuild(particles, box)) list.build(particles, box);
        evaluateLandscape(hertz, particles, box, list, jammedCoefficient, l);
        return l;
    }
};

Eigen::VectorXd flat(const Eigen::Matrix3Xd& m) { return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size()); }

double meanNormalForce(const Landscape& l)
{
    double sum = 0.0;
    for (const auto& c : l.contacts) sum += -c.firstDerivative;
    return l.contacts.empty() ? 0.0 : sum / static_cast<double>(l.contacts.size());
}

/// Median overlap of the contacts [m]: the length scale of the finite difference of H.
double medianOverlap(const Landscape& l, const ParticleSystem& p)
{
    std::vector<double> overlaps;
    for (const auto& c : l.contacts) overlaps.push_back(p.radius(c.i) + p.radius(c.j) - c.distance);
    if (overlaps.empty()) return 0.0;
    std::nth_element(overlaps.begin(), overlaps.begin() + static_cast<long>(overlaps.size() / 2), overlaps.end());
    return overlaps[overlaps.size() / 2];
}

/// Fills the quasi-stationarity measures of `out` from the landscape `l` at x and its Hessian
/// eigen-decomposition: the share of F in soft modes, and the local quadratic model of E_J with
/// the full Hessian H_J = 2c_J (H² + D_g H), D_g H = Σ_k g_k ∂_k H the derivative of H along
/// g = ∇E (central difference over a step of 10⁻³ of the median overlap).
void jammedModel(LandscapeAt& at, const Eigen::VectorXd& x, const Landscape& l,
                 const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eigenOfH, const EndStateParams& params,
                 EndState& out)
{
    const Index n = at.particles.size();
    const Eigen::VectorXd g = -flat(l.force);
    const double gNorm = g.norm();
    if (!(gNorm > 0.0)) {
        out.softForceFraction = 0.0;
        out.jammedMinimumFraction = 0.0;
        return;
    }
    const Eigen::VectorXd& lambda = eigenOfH.eigenvalues();
    const double soft = params.softModeTolerance * lambda.cwiseAbs().maxCoeff();
    const Eigen::VectorXd modal = eigenOfH.eigenvectors().transpose() * g;
    double inSoft = 0.0;
    for (Index k = 0; k < modal.size(); ++k)
        if (std::abs(lambda(k)) < soft) inSoft += modal(k) * modal(k);
    out.softForceFraction = inSoft / (gNorm * gNorm);

    const Eigen::MatrixXd h = hessianOfEnergy(l, n);
    const Eigen::VectorXd u = g / gNorm;
    const double epsilon = 1e-3 * medianOverlap(l, at.particles) / std::max(1e-300, u.cwiseAbs().maxCoeff());
    Landscape plus, minus;
    at(x + epsilon * u, plus);
    const Eigen::MatrixXd hPlus = hessianOfEnergy(plus, n);
    at(x - epsilon * u, minus);
    const Eigen::MatrixXd derivative = (hPlus - hessianOfEnergy(minus, n)) * (gNorm / (2.0 * epsilon));
    Eigen::MatrixXd hJ = 2.0 * params.jammedCoefficient * (h * h + derivative);
    hJ = 0.5 * (hJ + hJ.transpose()).eval(); // the difference quotient is symmetric only to rounding
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigenOfJ(hJ);
    const Eigen::VectorXd& mu = eigenOfJ.eigenvalues();
    const double muMax = mu.cwiseAbs().maxCoeff();
    // H_J's spread is κ(H)², so its zero threshold sits just above double rounding of a dense
    // eigendecomposition, not at the zero-mode tolerance of H.
    const double zero = 1e-13 * muMax;
    out.jammedNegativeModes = (mu.array() < -params.negativeTolerance * muMax).count();
    const Eigen::VectorXd gradJ = 2.0 * params.jammedCoefficient * (h * g);
    const Eigen::VectorXd modalJ = eigenOfJ.eigenvectors().transpose() * gradJ;
    double decrease = 0.0;
    for (Index k = 0; k < mu.size(); ++k)
        if (mu(k) > zero) decrease += 0.5 * modalJ(k) * modalJ(k) / mu(k);
    const double eJ = params.jammedCoefficient * gNorm * gNorm;
    out.jammedMinimumFraction = std::max(0.0, eJ - decrease) / eJ;
}

} // namespace

minimize::DenseLandscape hertzDenseLandscape(const contact::Hertz& hertz, const ParticleSystem& particles,
                                             const Box& box, double skin, bool allImages)
{
    auto at = std::make_shared<LandscapeAt>(
        LandscapeAt{hertz, particles, box, neighbor::NeighborList(skin), 1.0, allImages});
    auto l = std::make_shared<Landscape>();
    return [at, l](const Eigen::VectorXd& x, Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) {
        (*at)(x, *l);
        gradient = -flat(l->force);
        hessian = hessianOfEnergy(*l, at->particles.size());
        return l->energy;
    };
}

EndState classifyEndState(const contact::Hertz& hertz, const ParticleSystem& particles, const Box& box,
                          const EndStateParams& params)
{
    const Index n = particles.size();
    EndState out;
    LandscapeAt at{hertz, particles, box, neighbor::NeighborList(params.skin), params.jammedCoefficient,
                   params.allImages};
    Eigen::VectorXd x = flat(particles.position);
    Landscape l;
    at(x, l);
    out.energy = l.energy;
    out.jammedEnergy = l.jammedEnergy;
    out.maxForce = l.force.colwise().norm().maxCoeff();
    out.rmsForce = std::sqrt(l.force.squaredNorm() / static_cast<double>(n));
    out.meanContactForce = meanNormalForce(l);
    out.contacts = static_cast<Index>(l.contacts.size());
    std::vector<neighbor::Pair> pairs;
    for (const auto& c : l.contacts) pairs.push_back({c.i, c.j});
    const auto z = observe::coordination(pairs, n, 4);
    out.coordination = z.meanContacts;
    out.rattlers = z.rattlers;

    if (params.stateOnly) return out;

    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigenOfH(hessianOfEnergy(l, n));
    out.spectrum = minimize::splitSpectrum(eigenOfH.eigenvalues(), params.zeroModeTolerance);
    const double negativeThreshold = -params.negativeTolerance * out.spectrum.maxAbs;
    const Index negative = (eigenOfH.eigenvalues().array() < negativeThreshold).count();
    jammedModel(at, x, l, eigenOfH, params, out);

    // Newton descends |∇E|² monotonically, so from a local minimum of E_J (≡ of |∇E|²) it cannot
    // move: it is run only where it can tell something (each iteration costs a dense
    // eigendecomposition, ~1 s for N = 200).
    const bool balanced = out.contacts == 0 || out.maxForce < params.forceTolerance * out.meanContactForce;
    const bool quasiStationary = !balanced && out.jammedNegativeModes == 0 && out.jammedMinimumFraction >= 0.5;
    out.newtonAttempted = !balanced && !quasiStationary && out.contacts > 0;
    if (out.newtonAttempted) {
        minimize::StationaryPointParams search;
        search.forceTolerance = params.forceTolerance * out.meanContactForce;
        search.maxDisplacement = 0.1 * particles.radius.minCoeff();
        search.zeroModeTolerance = params.zeroModeTolerance;
        search.maxIterations = params.newtonIterations;
        Eigen::VectorXd y = x;
        out.nearest = minimize::findStationaryPoint(y, hertzDenseLandscape(hertz, particles, box, params.skin, params.allImages), search);
    } else {
        out.nearest.end = balanced ? minimize::SearchEnd::Converged : minimize::SearchEnd::Stalled;
        out.nearest.startEnergy = out.nearest.energy = out.energy;
        out.nearest.startMaxForce = out.nearest.maxForce = out.maxForce;
        out.nearest.spectrum = out.spectrum;
    }

    ParticleSystem quenched = particles;
    out.inherent = minimize::quenchToMinimum(hertz, quenched, box, params.skin, 1e-9, 20000, params.allImages);
    if (out.inherent.energy > 0.0) {
        Landscape q;
        LandscapeAt atQuenched{hertz, quenched, box, neighbor::NeighborList(params.skin), params.jammedCoefficient,
                               params.allImages};
        atQuenched(flat(quenched.position), q);
        const Eigen::VectorXd mu =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hessianOfEnergy(q, n), Eigen::EigenvaluesOnly).eigenvalues();
        out.inherentNegativeModes = (mu.array() < -params.negativeTolerance * mu.cwiseAbs().maxCoeff()).count();
    }
    out.inherentIsMinimum = out.inherent.converged && out.inherentNegativeModes == 0;

    if (balanced)
        out.kind = negative == 0 ? EndStateKind::Minimum : EndStateKind::Saddle;
    else if (quasiStationary)
        out.kind = EndStateKind::QuasiStationary;
    else if (out.nearest.converged() && out.nearest.maxDisplacement < params.nearDistance * particles.radius.minCoeff())
        out.kind = EndStateKind::NearStationary;
    else
        out.kind = EndStateKind::Unresolved;
    return out;
}

} // namespace core::edwards
