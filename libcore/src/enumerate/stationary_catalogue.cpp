// SPDX-License-Identifier: MIT
/// Catalogue of distinct stationary points and their weighted averages.
#include "core/enumerate/stationary_catalogue.hpp"

#include "core/enumerate/cubic_symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace core::enumerate {

StationaryCatalogue::StationaryCatalogue(Box box, Eigen::VectorXi species, CatalogueParams params)
    : box_(box), species_(std::move(species)), params_(params)
{
    if (!(params_.alignmentTolerance > 0.0)) throw InputError("catalogue: the alignment tolerance must be > 0 m");
}

std::pair<Index, bool> StationaryCatalogue::insert(StationaryRecord candidate, Index search)
{
    for (std::size_t k = 0; k < records_.size(); ++k) {
        StationaryRecord& r = records_[k];
        if (std::abs(r.energy - candidate.energy) > params_.energyTolerance * std::max(r.energy, candidate.energy))
            continue;
        if (r.eigenvalues.size() != candidate.eigenvalues.size()) continue;
        const double scale = std::max(r.eigenvalues.cwiseAbs().maxCoeff(), candidate.eigenvalues.cwiseAbs().maxCoeff());
        if ((r.eigenvalues - candidate.eigenvalues).cwiseAbs().maxCoeff() > params_.spectrumTolerance * scale) continue;
        if (align(r.position, candidate.position, species_, box_, params_.alignmentTolerance)) {
            ++r.timesFound;
            return {static_cast<Index>(k), false};
        }
        ++collisions_;
    }
    candidate.symmetryNumber = symmetryNumber(candidate.position, species_, box_, params_.alignmentTolerance);
    candidate.timesFound = 1;
    candidate.firstFound = search;
    records_.push_back(std::move(candidate));
    return {static_cast<Index>(records_.size()) - 1, true};
}

double logClassWeight(const StationaryRecord& record, double temperature, ClassWeight weight)
{
    const double base = -record.energy / temperature - std::log(static_cast<double>(record.symmetryNumber));
    switch (weight) {
    case ClassWeight::MakseKurchan: return base - record.logPseudoDeterminant;
    case ClassWeight::HarmonicBasin: return base - 0.5 * record.logPseudoDeterminant;
    case ClassWeight::Flat: return base;
    }
    return base;
}

ClassAverage weighClasses(const std::vector<StationaryRecord>& records, double temperature, ClassWeight weight,
                          const std::function<bool(const StationaryRecord&)>& select)
{
    if (!(temperature > 0.0)) throw InputError("weighClasses: the temperature must be > 0 J");
    ClassAverage out;
    out.probability.assign(records.size(), 0.0);
    double maxLog = -INFINITY;
    for (const auto& r : records)
        if (select(r)) maxLog = std::max(maxLog, logClassWeight(r, temperature, weight));
    if (!std::isfinite(maxLog)) throw InputError("weighClasses: no class selected");
    double total = 0.0;
    for (std::size_t k = 0; k < records.size(); ++k)
        if (select(records[k])) {
            out.probability[k] = std::exp(logClassWeight(records[k], temperature, weight) - maxLog);
            total += out.probability[k];
        }
    double sumSquares = 0.0;
    for (std::size_t k = 0; k < records.size(); ++k) {
        out.probability[k] /= total;
        out.meanEnergy += out.probability[k] * records[k].energy;
        sumSquares += out.probability[k] * out.probability[k];
    }
    out.effectiveClasses = 1.0 / sumSquares;
    return out;
}

} // namespace core::enumerate
