// SPDX-License-Identifier: MIT
/// enumerate_stationary's HDF5 catalogue and text table.
#include "enumeration_output.hpp"

#include "core/io/h5_file.hpp"
#include "core/io/provenance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace enumerate_stationary {

namespace {

using core::enumerate::ClassWeight;
using core::enumerate::StationaryRecord;

constexpr std::int64_t kSchemaVersion = 1;

bool isRegular(const StationaryRecord& r) { return r.extraZeroModes() == 0; }

std::vector<double> temperaturesOf(const Config& c, const std::vector<StationaryRecord>& records)
{
    if (!c.temperatures.empty()) return c.temperatures;
    double low = INFINITY, high = -INFINITY;
    for (const auto& r : records)
        if (r.isMinimum() && isRegular(r)) {
            low = std::min(low, r.energy);
            high = std::max(high, r.energy);
        }
    const double spread = std::isfinite(low) && high > low ? high - low : records.front().energy;
    std::vector<double> out;
    for (int k = -3; k <= 1; ++k) out.push_back(spread * std::pow(10.0, k));
    return out;
}

struct WeightRow {
    double temperature;
    double mkMinima, isMinima, flatMinima, mkStationary;
    double singularShare; ///< MK weight of the singular (extra zero modes) classes at the harmonic level, relative
};

template <class Get>
std::vector<double> column(const std::vector<StationaryRecord>& r, Get get)
{
    std::vector<double> v;
    for (const auto& x : r) v.push_back(static_cast<double>(get(x)));
    return v;
}

} // namespace

std::string tablePath(const std::string& out)
{
    return (out.size() > 3 && out.substr(out.size() - 3) == ".h5" ? out.substr(0, out.size() - 3) : out) + ".txt";
}

void writeCatalogue(const Config& c, const core::enumerate::SmallSystem& system, const core::enumerate::Enumeration& result)
{
    const auto& records = result.catalogue.records();
    const auto n = static_cast<core::Index>(records.size());
    const core::Index particles = system.particles.size();
    const auto minimumSelected = [](const StationaryRecord& r) { return r.isMinimum() && isRegular(r); };
    const auto regular = [](const StationaryRecord& r) { return isRegular(r); };
    const bool anyMinimum = std::any_of(records.begin(), records.end(), minimumSelected);
    std::vector<WeightRow> weights;
    for (double t : temperaturesOf(c, records)) {
        WeightRow w{t, NAN, NAN, NAN, NAN, NAN};
        if (anyMinimum) {
            w.mkMinima = weighClasses(records, t, ClassWeight::MakseKurchan, minimumSelected).meanEnergy;
            w.isMinima = weighClasses(records, t, ClassWeight::HarmonicBasin, minimumSelected).meanEnergy;
            w.flatMinima = weighClasses(records, t, ClassWeight::Flat, minimumSelected).meanEnergy;
        }
        if (std::any_of(records.begin(), records.end(), regular))
            w.mkStationary = weighClasses(records, t, ClassWeight::MakseKurchan, regular).meanEnergy;
        weights.push_back(w);
    }

    const std::string table = tablePath(c.out);
    auto file = core::io::H5File::create(c.out);
    core::io::writeProvenance(file, "enumerate_stationary", static_cast<int>(kSchemaVersion));
    file.setAttribute("/", "seed", static_cast<std::uint64_t>(c.enumeration.seed));
    file.setAttribute("/config", "system.large-count", static_cast<std::int64_t>(c.system.largeCount));
    file.setAttribute("/config", "system.small-count", static_cast<std::int64_t>(c.system.smallCount));
    file.setAttribute("/config", "system.large-radius", c.system.largeRadius);
    file.setAttribute("/config", "system.size-ratio", c.system.sizeRatio);
    file.setAttribute("/config", "system.phi", c.system.phi);
    file.setAttribute("/config", "enumerate.searches", static_cast<std::int64_t>(c.enumeration.searches));
    file.setAttribute("/config", "enumerate.raw-fraction", c.enumeration.rawFraction);
    file.setAttribute("/config", "enumerate.max-relax-steps", static_cast<std::int64_t>(c.enumeration.maxRelaxSteps));
    file.setAttribute("/config", "enumerate.zero-mode-tolerance", c.enumeration.zeroModeTolerance);
    file.setAttribute("/config", "enumerate.relative-force-tolerance", c.enumeration.relativeForceTolerance);
    file.setAttribute("/config", "enumerate.relative-alignment-tolerance", c.enumeration.relativeAlignmentTolerance);
    file.setAttribute("/config", "units", "large-radius: m; other keys dimensionless");
    const std::vector<double> radius(system.particles.radius.data(), system.particles.radius.data() + particles);
    file.writeDataset("/scene/radius", radius, {particles}, "m");
    std::vector<std::int64_t> species(system.species.data(), system.species.data() + particles);
    file.writeDataset("/scene/species", species, {particles}, "1", "1 large, 0 small");
    const std::vector<double> length{system.box.length().x(), system.box.length().y(), system.box.length().z()};
    file.writeDataset("/scene/box_length", length, {3}, "m");

    const auto ints = [&](const char* name, auto get, const char* description) {
        std::vector<std::int64_t> v;
        for (const auto& r : records) v.push_back(static_cast<std::int64_t>(get(r)));
        file.writeDataset(std::string("/classes/") + name, v, {n}, "1", description);
    };
    const auto doubles = [&](const char* name, auto get, const char* unit, const char* description) {
        file.writeDataset(std::string("/classes/") + name, column(records, get), {n}, unit, description);
    };
    doubles("energy", [](const auto& r) { return r.energy; }, "J", "E at the stationary point");
    doubles("max_force", [](const auto& r) { return r.maxForce; }, "N", "max_i |grad_i E|");
    doubles("log_pseudo_determinant", [](const auto& r) { return r.logPseudoDeterminant; }, "1",
            "ln |det' H| with H in N/m, over the non-zero modes");
    doubles("marginality", [](const auto& r) { return r.marginality; }, "1", "min non-zero |lambda| / max |lambda|");
    ints("index", [](const auto& r) { return r.index; }, "negative Hessian modes");
    ints("zero_modes", [](const auto& r) { return r.zeroModes; }, "zero modes, 3 translations included");
    ints("extra_zero_modes", [](const auto& r) { return r.extraZeroModes(); }, "zero modes beyond the 3 translations");
    ints("contacts", [](const auto& r) { return r.contacts; }, "contacting images");
    ints("rattlers", [](const auto& r) { return r.rattlers; }, "spheres with < 4 contacts");
    ints("symmetry_number", [](const auto& r) { return r.symmetryNumber; },
         "order of the stabiliser in (permutations of equal spheres) x O_h x translations");
    ints("times_found", [](const auto& r) { return r.timesFound; }, "searches that ended in this class");
    ints("first_found", [](const auto& r) { return r.firstFound; }, "0-based search that found it first");
    std::vector<double> positions, spectra;
    for (const auto& r : records) {
        for (core::Index p = 0; p < particles; ++p)
            for (int a = 0; a < 3; ++a) positions.push_back(r.position(a, p));
        for (core::Index k = 0; k < r.eigenvalues.size(); ++k) spectra.push_back(r.eigenvalues(k));
    }
    file.writeDataset("/classes/position", positions, {n, particles, 3}, "m", "one representative per class");
    file.writeDataset("/classes/eigenvalues", spectra, {n, 3 * particles}, "N/m", "Hessian of E, ascending");

    std::size_t maxIndex = 0;
    for (const auto& d : result.curve) maxIndex = std::max(maxIndex, d.distinctByIndex.size());
    std::vector<std::int64_t> searches, distinct;
    for (const auto& d : result.curve) {
        searches.push_back(d.searches);
        for (std::size_t k = 0; k < maxIndex; ++k)
            distinct.push_back(k < d.distinctByIndex.size() ? d.distinctByIndex[k] : 0);
    }
    file.writeDataset("/discovery/searches", searches, {static_cast<core::Index>(searches.size())}, "1");
    file.writeDataset("/discovery/distinct_by_index", distinct, {static_cast<core::Index>(searches.size()), static_cast<core::Index>(maxIndex)}, "1",
                      "distinct classes of index k (column) after that many searches (row)");
    file.setAttribute("/discovery", "converged", static_cast<std::int64_t>(result.converged));
    file.setAttribute("/discovery", "stalled", static_cast<std::int64_t>(result.stalled));
    file.setAttribute("/discovery", "unfinished", static_cast<std::int64_t>(result.unfinished));
    file.setAttribute("/discovery", "contactless", static_cast<std::int64_t>(result.contactless));
    file.setAttribute("/discovery", "fingerprint_collisions", static_cast<std::int64_t>(result.catalogue.fingerprintCollisions()));

    std::vector<double> wt, mk, is, flat, mkAll;
    for (const auto& w : weights) {
        wt.push_back(w.temperature);
        mk.push_back(w.mkMinima);
        is.push_back(w.isMinima);
        flat.push_back(w.flatMinima);
        mkAll.push_back(w.mkStationary);
    }
    const auto m = static_cast<core::Index>(weights.size());
    file.writeDataset("/weights/temperature", wt, {m}, "J");
    file.writeDataset("/weights/mean_energy_mk_minima", mk, {m}, "J", "<E> over regular minima, w = e^{-E/T}/(sigma |det' H|)");
    file.writeDataset("/weights/mean_energy_harmonic_minima", is, {m}, "J", "<E> over regular minima, w = e^{-E/T}/(sigma sqrt det' H)");
    file.writeDataset("/weights/mean_energy_flat_minima", flat, {m}, "J", "<E> over regular minima, w = e^{-E/T}/sigma");
    file.writeDataset("/weights/mean_energy_mk_stationary", mkAll, {m}, "J",
                      "<E> over all regular stationary points (no extra zero modes), w = e^{-E/T}/(sigma |det' H|)");

    // The text table: written beside, renamed only once complete.
    const std::string tmp = table + ".tmp";
    {
        std::ofstream t(tmp);
        if (!t) throw core::InputError("cannot write " + tmp);
        t << "# enumerate_stationary: " << particles << " spheres (" << c.system.largeCount << " of R_L = " << c.system.largeRadius
          << " m, " << c.system.smallCount << " of " << c.system.sizeRatio << " R_L), phi = " << c.system.phi
          << ", cube L = " << system.box.length().x() << " m, all images\n";
        t << "# searches " << c.enumeration.searches << ": converged " << result.converged << ", stalled " << result.stalled
          << ", unfinished " << result.unfinished << ", contactless " << result.contactless << ", fingerprint collisions "
          << result.catalogue.fingerprintCollisions() << "\n";
        t << "# class  E[J]  index  zero_modes  extra_zero  ln|det'H|[ln(N/m)]  marginality  contacts  rattlers  sigma  times_found  first_found\n";
        t << std::setprecision(10);
        for (std::size_t k = 0; k < records.size(); ++k) {
            const auto& r = records[k];
            t << k << "  " << r.energy << "  " << r.index << "  " << r.zeroModes << "  " << r.extraZeroModes() << "  "
              << r.logPseudoDeterminant << "  " << std::setprecision(4) << r.marginality << std::setprecision(10) << "  "
              << r.contacts << "  " << r.rattlers << "  " << r.symmetryNumber << "  " << r.timesFound << "  " << r.firstFound
              << "\n";
        }
        t << "# discovery curve: searches, distinct classes by index 0.." << (maxIndex ? maxIndex - 1 : 0) << "\n";
        for (const auto& d : result.curve) {
            t << "#   " << d.searches;
            for (std::size_t k = 0; k < maxIndex; ++k) t << "  " << (k < d.distinctByIndex.size() ? d.distinctByIndex[k] : 0);
            t << "\n";
        }
        t << "# weighted <E> [J]: T  MK(minima)  harmonic-IS(minima)  flat(minima)  MK(all regular stationary points)\n";
        for (const auto& w : weights)
            t << "#   " << w.temperature << "  " << w.mkMinima << "  " << w.isMinima << "  " << w.flatMinima << "  " << w.mkStationary
              << "\n";
        if (!t) throw core::InputError("cannot write " + tmp);
    }
    try {
        file.commit();
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    if (std::rename(tmp.c_str(), table.c_str()) != 0) throw core::InputError("cannot rename " + tmp + " to " + table);
}

} // namespace enumerate_stationary
