// SPDX-License-Identifier: MIT
/// linearResponseScan<Law>: the probe-force scan that decides which forces respond linearly.
#pragma once

#include "results.hpp"

#include "core/io/h5_file.hpp"
#include "core/observe/linear_response.hpp"
#include "core/observe/thermo.hpp"
#include "core/simulation.hpp"
#include "core/switch_on_response.hpp"

#include <iomanip>
#include <iostream>
#include <span>
#include <string>
#include <vector>

namespace shear_md {

/// What a scan is run on and how it is written.
struct ScanSpec {
    std::string name;            ///< "mobility" or "isf": group /linear_response/<name>
    std::vector<double> forces;  ///< f [N], ascending
    double wavenumber = 0.0;     ///< k [1/m] of the ISF force −f ε sin(kz); 0 for the constant force
    core::Index lags = 0;        ///< samples per realisation (the long run's longest lag)
    core::Index every = 1;       ///< steps between samples
    core::Index realisations = 4;
    std::uint64_t seed = 1;      ///< charges: the same for every force (common random numbers)
    double forceScale = 1.0;     ///< P d_L², to print f/(P d²)
};

/// The paper's linearity scan (its Fig. 1 inset), done by the switch-on protocol: a copy of the
/// sheared simulation `from` is run for a short time, and at each of `realisations` origins one
/// replica per force branches from it with the force switched on (SwitchOnResponse). Every force
/// sees the same origins and the same charges, so the spread of R/f across forces measures the
/// non-linearity and not the noise. The response is R(t*)/f at the longest lag t*: AD/f for the
/// constant force (→ χ_z t*), χ_k(t*) = k⟨ε Δcos kz⟩/f for the ISF force. The detector then walks
/// the forces upwards (observe::detectLinearRange). `from` is not advanced: the long run that
/// follows is the same as without a scan.
template <class Law>
core::observe::LinearRange linearResponseScan(const core::Simulation<Law>& from, const Law& law, const ScanSpec& spec,
                                              core::io::H5File& file)
{
    using namespace core;
    Simulation<Law> main = Simulation<Law>::fromState(from.state(), law);
    main.setThreads(from.threads());
    const Index spacing = std::max<Index>(1, spec.lags / 2);
    std::vector<SwitchOnResponse<Law>> responses;
    responses.reserve(spec.forces.size());
    for (const double f : spec.forces)
        responses.emplace_back(law, f, spec.lags, spacing, spec.realisations, spec.seed, spec.wavenumber);
    const Index samples = spacing * (spec.realisations - 1) + spec.lags + 2;
    std::cout << "linear-response scan (" << spec.name << "): " << spec.forces.size() << " forces x "
              << spec.realisations << " realisations, " << samples * spec.every << " steps ...\n"
              << std::flush;
    for (Index s = 1; s <= samples * spec.every; ++s) {
        const bool observe = s % spec.every == 0;
        main.step(observe);
        for (auto& r : responses) r.step();
        if (observe)
            for (auto& r : responses) r.sample(main);
    }

    const double scale = spec.wavenumber > 0.0 ? spec.wavenumber : 1.0;
    std::vector<observe::ResponseAtForce> points;
    const auto lagCount = static_cast<std::size_t>(spec.lags + 1);
    std::vector<double> curves; // forces × lags: R(t)/f, for the collapse figure
    for (std::size_t i = 0; i < responses.size(); ++i) {
        const auto& r = responses[i];
        if (r.completed() < 2)
            throw InputError("linear-response scan: fewer than 2 realisations completed; lengthen measure.max-lag");
        const Eigen::VectorXd mean = (scale / r.force()) * r.mean(observe::kAll);
        const Eigen::VectorXd error = (scale / r.force()) * r.standardError(observe::kAll);
        points.push_back({r.force(), mean[spec.lags], error[spec.lags]});
        curves.insert(curves.end(), mean.data(), mean.data() + lagCount);
    }
    const observe::LinearRange range = observe::detectLinearRange(points);

    const std::string unit = spec.wavenumber > 0.0 ? "J-1" : "s kg-1 s"; // χ_k(t*), or AD/f = χ t*
    const std::string group = "/linear_response/" + spec.name;
    std::vector<double> force, response, responseErr, accepted;
    std::cout << "         f [N]      f/(P d^2)     R(t*)/f            accepted\n";
    for (const auto& p : points) {
        const bool in = std::find(range.accepted.begin(), range.accepted.end(), p.force) != range.accepted.end();
        force.push_back(p.force);
        response.push_back(p.response);
        responseErr.push_back(p.error);
        accepted.push_back(in ? 1.0 : 0.0);
        std::cout << "  " << std::setw(12) << std::setprecision(4) << p.force << std::setw(14) << p.force / spec.forceScale
                  << "   " << std::setw(10) << p.response << " +- " << std::setw(8) << std::setprecision(2) << p.error
                  << "   " << (in ? "yes" : "NO: non-linear, not used") << "\n";
    }
    std::cout << "  linear range: " << std::setprecision(4) << range.smallestForce << " to " << range.largestForce
              << " N (f/(P d^2) up to " << range.largestForce / spec.forceScale << ")\n";
    const io::Shape shape{static_cast<Index>(points.size())};
    file.writeDataset(group + "/force", std::span<const double>(force), shape, "N", "probe forces of the scan");
    file.writeDataset(group + "/response", std::span<const double>(response), shape, unit,
                      "R(t*)/f at the longest lag t*, mean over realisations");
    file.writeDataset(group + "/response_err", std::span<const double>(responseErr), shape, unit,
                      "standard error over realisations");
    file.writeDataset(group + "/accepted", std::span<const double>(accepted), shape, "1",
                      "1 inside the linear range (detectLinearRange, 3 sigma and 5%), 0 flagged");
    file.writeDataset(group + "/response_curves", std::span<const double>(curves),
                      io::Shape{static_cast<Index>(points.size()), spec.lags + 1}, unit,
                      "R(t)/f per force (rows) and lag (columns, every sample): the collapse test");
    file.setAttribute(group, "realisations", static_cast<std::int64_t>(spec.realisations));
    file.setAttribute(group, "sample_steps", static_cast<std::int64_t>(spec.every));
    writeResult(file, "linear_response/" + spec.name + "_largest_linear_force", range.largestForce, 0.0, "N",
                "largest force of the scan inside the linear range");
    return range;
}

} // namespace shear_md
