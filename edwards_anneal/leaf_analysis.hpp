// SPDX-License-Identifier: MIT
/// LeafAnalysis: what the end of an annealing path is — residual forces, contacts, rattlers, and
/// whether it is a minimum of E (E_J = 0 also at saddles and maxima, physics.md §6.3).
#pragma once

#include "core/edwards/edwards_sampler.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/minimize/inherent_structure.hpp"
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
    // The inherent structure: the minimum of E below the end state (core/minimize/inherent_structure.hpp).
    double inherentEnergy = 0.0;     ///< E_inherent [J]
    double quenchEnergyChange = 0.0; ///< (E − E_inherent)/E: ~0 when the path ends on a minimum
    core::Index quenchSteps = 0;
    bool quenchConverged = false;    ///< FIRE reached max|F| < 1e-9 ⟨F_n⟩
    core::Index inherentNegativeModes = 0; ///< Hessian eigenvalues below −tol λ_max at the inherent structure (0 expected)
};

/// Hessian eigenvalues of E for the contacts of `l`, ascending.
inline Eigen::VectorXd hessianEigenvalues(const core::edwards::Landscape& l, core::Index n)
{
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(core::edwards::hessianOfEnergy(l, n), Eigen::EigenvaluesOnly).eigenvalues();
}

/// The inherent structure of the end state and its check: a FIRE quench of E alone (no E_J), then
/// the Hessian at the minimum it reaches (no eigenvalue below −tolerance·λ_max).
inline void quenchCheck(const core::edwards::EdwardsSampler& sampler, double tolerance, LeafAnalysis& out,
                        const core::contact::Hertz& hertz, double skin)
{
    core::ParticleSystem p = sampler.particles();
    const core::minimize::InherentStructure r = core::minimize::quenchToMinimum(hertz, p, sampler.box(), skin);
    out.inherentEnergy = r.energy;
    out.quenchEnergyChange = (out.energy - r.energy) / out.energy;
    out.quenchSteps = r.steps;
    out.quenchConverged = r.converged;
    core::neighbor::NeighborList list(skin);
    list.build(p, sampler.box());
    core::edwards::Landscape l;
    core::edwards::evaluateLandscape(hertz, p, sampler.box(), list, 1.0, l);
    const Eigen::VectorXd lambda = hessianEigenvalues(l, p.size());
    out.inherentNegativeModes = (lambda.array() < -tolerance * lambda.maxCoeff()).count();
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
    const Eigen::VectorXd lambda = hessianEigenvalues(l, n);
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
    quenchCheck(sampler, tolerance, out, hertz, skin);
    return out;
}

} // namespace edwards_anneal
