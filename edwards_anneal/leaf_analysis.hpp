// SPDX-License-Identifier: MIT
/// LeafAnalysis: what the end of an annealing path is — residual forces, contacts, rattlers, and
/// whether it is a minimum of E (E_J = 0 also at saddles and maxima, physics.md §6.3).
#pragma once

#include "core/edwards/edwards_sampler.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/minimize/fire.hpp"
#include "core/observe/thermo.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace edwards_anneal {

struct LeafAnalysis {
    double energy = 0.0;          ///< E [J]
    double jammedEnergy = 0.0;    ///< E_J [J]
    double maxForce = 0.0;        ///< max_i |F_i| [N]
    double rmsForce = 0.0;        ///< sqrt(Σ|F_i|²/N) [N]
    double meanContactForce = 0.0; ///< ⟨F_n⟩ over contacts [N], the scale of maxForce
    double coordination = 0.0;    ///< Z without rattlers
    core::Index rattlers = 0;
    double minEigenvalue = 0.0;   ///< smallest eigenvalue of the Hessian of E [N/m]
    double maxEigenvalue = 0.0;   ///< largest [N/m]
    double smallestNonZero = 0.0; ///< smallest eigenvalue above the zero-mode threshold [N/m]
    core::Index zeroModes = 0;    ///< |λ| ≤ 1e-10 λ_max (translations, rattlers)
    core::Index negativeModes = 0; ///< λ < −tol λ_max
    bool isMinimum = false;
    double quenchEnergyChange = 0.0; ///< (E − E_FIRE)/E after a FIRE quench of E from the state
    core::Index quenchSteps = 0;
    bool quenchConverged = false;
};

/// A FIRE quench of E alone (no E_J) from the sampler's state, to max|F| < 1e-9 ⟨F_n⟩: a minimum
/// leaves E unchanged, from a saddle or a maximum FIRE descends and E drops.
inline void quenchCheck(const core::edwards::EdwardsSampler& sampler, double meanContactForce, LeafAnalysis& out,
                        const core::contact::Hertz& hertz, double skin)
{
    core::ParticleSystem p = sampler.particles();
    core::Box box = sampler.box();
    core::neighbor::NeighborList list(skin);
    list.build(p, box);
    core::edwards::Landscape l;
    const auto evaluate = [&](Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
        p.position = x;
        core::integrate::wrapAll(p, box);
        x = p.position;
        if (list.needsRebuild(p, box)) list.build(p, box);
        core::edwards::evaluateLandscape(hertz, p, box, list, 1.0, l);
        f = l.force;
        return l.energy;
    };
    Eigen::Matrix3Xd x = p.position;
    Eigen::Matrix3Xd f;
    evaluate(x, f);
    const double omega = core::edwards::maxAngularFrequency(l, p, 1.0, 0.0);
    core::minimize::FireParams params;
    params.timeStep = 0.1 / omega;
    params.maxTimeStep = 1.0 / omega;
    params.forceTolerance = 1e-9 * meanContactForce;
    params.maxSteps = 20000;
    const core::minimize::FireResult r = core::minimize::fireMinimize(x, p.inverseMass, params, evaluate);
    out.quenchEnergyChange = (out.energy - r.energy) / out.energy;
    out.quenchSteps = r.steps;
    out.quenchConverged = r.converged;
}

/// Analyses the sampler's current state. The Hessian test is dense (3N×3N, Eigen's
/// SelfAdjointEigenSolver): 0.1 s for N = 200. A state is a minimum of E when no eigenvalue lies
/// below −tolerance·λ_max; eigenvalues within ±1e-10 λ_max are zero modes (the 3 translations and
/// rattlers), excluded from the smallest non-zero one. A FIRE quench of E (quenchCheck) is the
/// second, independent test.
inline LeafAnalysis analyseLeaf(const core::edwards::EdwardsSampler& sampler, double tolerance,
                                const core::contact::Hertz& hertz, double skin)
{
    const core::edwards::Landscape& l = sampler.landscape();
    const core::Index n = sampler.particles().size();
    LeafAnalysis out;
    out.energy = l.energy;
    out.jammedEnergy = l.jammedEnergy;
    out.maxForce = l.force.colwise().norm().maxCoeff();
    out.rmsForce = std::sqrt(l.force.squaredNorm() / static_cast<double>(n));
    std::vector<core::neighbor::Pair> pairs;
    double forceSum = 0.0;
    for (const auto& c : l.contacts) {
        pairs.push_back({c.i, c.j});
        forceSum += -c.firstDerivative;
    }
    out.meanContactForce = l.contacts.empty() ? 0.0 : forceSum / static_cast<double>(l.contacts.size());
    const auto z = core::observe::coordination(pairs, n, 4);
    out.coordination = z.meanContacts;
    out.rattlers = z.rattlers;
    const Eigen::VectorXd lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(core::edwards::hessianOfEnergy(l, n), Eigen::EigenvaluesOnly).eigenvalues();
    out.minEigenvalue = lambda.minCoeff();
    out.maxEigenvalue = lambda.maxCoeff();
    const double zero = 1e-10 * out.maxEigenvalue;
    out.smallestNonZero = out.maxEigenvalue;
    for (const double v : lambda) {
        if (std::abs(v) <= zero) ++out.zeroModes;
        else if (v > 0.0) out.smallestNonZero = std::min(out.smallestNonZero, v);
        if (v < -tolerance * out.maxEigenvalue) ++out.negativeModes;
    }
    out.isMinimum = out.negativeModes == 0;
    quenchCheck(sampler, out.meanContactForce, out, hertz, skin);
    return out;
}

} // namespace edwards_anneal
