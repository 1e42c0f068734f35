// SPDX-License-Identifier: MIT
/// Stationary points of a tiny periodic Hertz packing from random starts.
#include "core/enumerate/stationary_enumeration.hpp"

#include "core/edwards/end_state.hpp"
#include "core/edwards/jammed_energy.hpp"
#include "core/integrate/velocity_verlet.hpp"
#include "core/minimize/inherent_structure.hpp"
#include "core/random/random_stream.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace core::enumerate {

SmallSystem makeSmallSystem(const SmallSystemSpec& spec, const contact::Material& material)
{
    validate(material);
    requireInRange(spec.largeCount >= 1, "system.large-count", static_cast<double>(spec.largeCount), ">= 1");
    requireInRange(spec.smallCount >= 0, "system.small-count", static_cast<double>(spec.smallCount), ">= 0");
    requireInRange(spec.largeRadius > 0.0 && std::isfinite(spec.largeRadius), "system.large-radius", spec.largeRadius, "> 0 m");
    requireInRange(spec.sizeRatio > 0.0 && spec.sizeRatio <= 1.0, "system.size-ratio", spec.sizeRatio, "(0, 1]");
    requireInRange(spec.phi > 0.0 && spec.phi < 1.0, "system.phi", spec.phi, "(0, 1)");
    const Index n = spec.largeCount + spec.smallCount;
    SmallSystem s;
    Eigen::VectorXd radii(n);
    s.species.resize(n);
    double volume = 0.0;
    for (Index p = 0; p < n; ++p) {
        const bool large = p < spec.largeCount;
        radii(p) = large ? spec.largeRadius : spec.sizeRatio * spec.largeRadius;
        s.species(p) = large ? 1 : 0;
        volume += 4.0 / 3.0 * M_PI * std::pow(radii(p), 3);
    }
    s.particles = ParticleSystem(n);
    s.particles.setSpheres(radii, s.species, material.density);
    const double length = std::cbrt(volume / spec.phi);
    if (length <= 2.0 * spec.largeRadius) {
        std::ostringstream msg;
        msg << "system: the cube of side " << length << " m (phi = " << spec.phi << ", " << n
            << " spheres) is smaller than a large sphere's diameter " << 2.0 * spec.largeRadius
            << " m, so a sphere would overlap its own image; use more spheres or a lower phi";
        throw InputError(msg.str());
    }
    s.box = Box(Vec3::Constant(length));
    s.hertz = contact::Hertz{{material.effectiveModulus(), 0.0}};
    return s;
}

StationaryRecord describeStationaryPoint(const SmallSystem& system, const Eigen::Matrix3Xd& position,
                                         double zeroModeTolerance)
{
    const Index n = system.particles.size();
    ParticleSystem p = system.particles;
    p.position = position;
    integrate::wrapAll(p, system.box);
    edwards::Landscape l;
    edwards::evaluateLandscapeAllImages(system.hertz, p, system.box, 0.0, l);
    StationaryRecord r;
    r.position = p.position;
    r.energy = l.energy;
    r.maxForce = l.force.colwise().norm().maxCoeff();
    r.contacts = static_cast<Index>(l.contacts.size());
    Eigen::VectorXi perSphere = Eigen::VectorXi::Zero(n);
    for (const auto& c : l.contacts) {
        ++perSphere(c.i);
        ++perSphere(c.j);
    }
    r.rattlers = (perSphere.array() < 4).count();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(edwards::hessianOfEnergy(l, n), Eigen::EigenvaluesOnly);
    r.eigenvalues = eigen.eigenvalues();
    const minimize::HessianSpectrum s = minimize::splitSpectrum(r.eigenvalues, zeroModeTolerance);
    r.index = s.negativeModes;
    r.zeroModes = s.zeroModes;
    r.logPseudoDeterminant = s.logPseudoDeterminant;
    r.marginality = s.maxAbs > 0.0 ? s.smallestNonZero / s.maxAbs : 0.0;
    return r;
}

Enumeration enumerateStationaryPoints(const SmallSystem& system, const EnumerationParams& params,
                                      const std::function<void(Index, const Enumeration&)>& progress)
{
    requireInRange(params.searches >= 1, "enumerate.searches", static_cast<double>(params.searches), ">= 1");
    requireInRange(params.rawFraction >= 0.0 && params.rawFraction <= 1.0, "enumerate.raw-fraction", params.rawFraction,
                   "[0, 1]");
    const Index n = system.particles.size();
    const double length = system.box.length().x();
    const double largeRadius = system.particles.radius.maxCoeff();
    CatalogueParams cp;
    cp.alignmentTolerance = params.relativeAlignmentTolerance * largeRadius;
    Enumeration out{StationaryCatalogue(system.box, system.species, cp), {}, 0, 0, 0, 0};
    random::RandomStream rng(params.seed, random::StreamId::StationaryStarts);
    const minimize::DenseLandscape landscape =
        edwards::hertzDenseLandscape(system.hertz, system.particles, system.box, 1e-6, true); // skin unused with all images
    minimize::StationaryPointParams search;
    search.maxDisplacement = 0.1 * system.particles.radius.minCoeff();
    search.zeroModeTolerance = params.zeroModeTolerance;
    search.maxIterations = params.newtonIterations;
    for (Index k = 0; k < params.searches; ++k) {
        // Start: uniform positions, relaxed by FIRE for a log-uniform number of steps unless raw.
        ParticleSystem start = system.particles;
        for (Index p = 0; p < n; ++p)
            for (int a = 0; a < 3; ++a) start.position(a, p) = length * rng.uniform();
        if (rng.uniform() >= params.rawFraction) {
            const auto steps = static_cast<Index>(std::exp(rng.uniform() * std::log(static_cast<double>(params.maxRelaxSteps))));
            minimize::quenchToMinimum(system.hertz, start, system.box, 1e-6, 1e-9, std::max<Index>(steps, 1), true);
        }
        edwards::Landscape l;
        edwards::evaluateLandscapeAllImages(system.hertz, start, system.box, 0.0, l);
        double forceSum = 0.0;
        for (const auto& c : l.contacts) forceSum += -c.firstDerivative;
        if (l.contacts.empty()) {
            ++out.contactless;
        } else {
            search.forceTolerance = params.relativeForceTolerance * forceSum / static_cast<double>(l.contacts.size());
            Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(start.position.data(), 3 * n);
            const minimize::StationaryPoint end = minimize::findStationaryPoint(x, landscape, search);
            if (end.end == minimize::SearchEnd::Stalled) {
                ++out.stalled;
            } else if (end.end == minimize::SearchEnd::MaxIterations) {
                ++out.unfinished;
            } else {
                StationaryRecord r = describeStationaryPoint(system, Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, n),
                                                             params.zeroModeTolerance);
                if (r.contacts == 0 || r.rattlers == n) { // no sphere held by 4 contacts: not a jammed state
                    ++out.contactless;
                } else {
                    ++out.converged;
                    out.catalogue.insert(std::move(r), k);
                }
            }
        }
        if ((k + 1) % params.curveEvery == 0 || k + 1 == params.searches) {
            DiscoveryPoint d;
            d.searches = k + 1;
            for (const auto& r : out.catalogue.records()) {
                if (static_cast<Index>(d.distinctByIndex.size()) <= r.index)
                    d.distinctByIndex.resize(static_cast<std::size_t>(r.index) + 1, 0);
                ++d.distinctByIndex[static_cast<std::size_t>(r.index)];
            }
            out.curve.push_back(std::move(d));
        }
        if (progress) progress(k, out);
    }
    return out;
}

} // namespace core::enumerate
