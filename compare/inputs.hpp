// SPDX-License-Identifier: MIT
/// Readers of the two sides of the ergodicity test: shear_md's T_eff and energy series, and
/// edwards_anneal's leaves, with the checks that they describe the same system.
#pragma once

#include "compactivity.hpp"

#include "core/types.hpp"

#include <limits>
#include <string>
#include <vector>

namespace compare {

/// Which energy the two sides are compared on.
/// - Inherent: E of the inherent structures, the minima of E below each state: the
///   shear series /observables/inherent_energy (shear_md measure.inherent-every) against each
///   leaf's E_inherent. Both sides are then mechanically stable packings, the states Edwards'
///   ensemble is about; the annealing leaves themselves are not minima (they freeze with residual
///   forces, see edwards_anneal's is_minimum), and sheared states carry the rate's extra energy.
/// - Elastic (the default): E as sampled, /observables/elastic_energy against each leaf's E_final
///   (the paper's comparison and the E_final).
enum class EnergyKind { Inherent, Elastic };

/// "inherent" or "elastic".
const char* nameOf(EnergyKind kind);

/// What compare takes from one shear_md output (docs/shear_md.md, docs/results-format.md).
struct ShearInput {
    std::string path;
    std::string codeVersion;
    core::Index particles = 0;
    double phi = 0.0;                     ///< volume fraction [1]
    std::string effectiveTemperatureName; ///< "all/T_eff" or "all/T_eff_switch_on"
    double effectiveTemperature = 0.0;    ///< T_eff [J]
    double effectiveTemperatureError = 0.0; ///< its standard error [J]
    std::string energyName;               ///< the series compared: /observables/<energyName>
    std::vector<double> energy;           ///< /observables/<energyName>/value [J]
    std::vector<double> time;             ///< its sampling times [s]
    double pressure = 0.0;                ///< /results/pressure [Pa]: the scale of the dimensionless groups
    double largeDiameter = 0.0;           ///< d_L = 2 max radius [m]
    double shearRate = 0.0;               ///< /results/shear_rate [1/s]
    std::vector<double> prefixTime;       ///< /results/error_vs_time/time: run-time prefixes [s] (may be empty)
    std::vector<double> prefixEffectiveTemperatureError; ///< T_eff_err on each prefix [J]
    /// The inherent structures' contact pressure and residual σ_xy, at the times of `energy`
    /// (inherent kind, shear_md since the flat measure; empty otherwise) [Pa].
    std::vector<double> inherentPressure, inherentShearStress;
};

/// E along one annealing path (edwards_anneal /paths/<name>/{T_aux,E}/value), for the paper's
/// annealing figure.
struct AnnealPath {
    std::string name;
    std::vector<double> auxiliaryTemperature; ///< T_aux at each sample [J]
    std::vector<double> energy;               ///< E at each sample [J]
};

/// What compare takes from one edwards_anneal output.
struct AnnealInput {
    std::string path;
    std::string codeVersion;
    core::Index particles = 0;
    double phi = 0.0;               ///< volume fraction of the prepared packing [1]
    double temperatureUnit = 0.0;   ///< the schedule's temperature unit [J]
    std::vector<Leaf> leaves;       ///< every path with attribute leaf = 1
    /// per leaf: its trunk, "<file>:<root path>" (the root of its tree in /parameters/schedule:
    /// leaves branching off one trunk share its trajectory); "<file>:<leaf>" without a schedule
    std::vector<std::string> leafTrunk;
    core::Index trunks = 0;            ///< root paths of the schedule that have a leaf below them
    double annealingSteps = std::numeric_limits<double>::quiet_NaN(); ///< steps of segments that ramp T* or T_aux
    double totalSteps = std::numeric_limits<double>::quiet_NaN();     ///< steps of all segments
    std::vector<AnnealPath> paths;  ///< every path (leaves and branches) with its E series
    /// "edwards_anneal" (the Makse–Kurchan protocol, leaves at T_aux → 0) or "replica_exchange"
    /// (the canonical inherent-structure ensemble, readEnsemble)
    std::string program = "edwards_anneal";
};

/// @throws core::InputError naming the file: not HDF5, `program` ≠ shear_md, an unknown
///         schema_version, no T_eff (neither all/T_eff nor all/T_eff_switch_on), no energy series of `kind`
ShearInput readShear(const std::string& path, EnergyKind kind = EnergyKind::Elastic);
/// An edwards_anneal output, or a replica_exchange one (readEnsemble, with `ensembleBlocks`).
/// @throws core::InputError naming the file: not HDF5, `program` neither edwards_anneal nor
///         replica_exchange, an unknown schema_version, no /results/paths, no leaf, or a leaf
///         without the energy of `kind` (a replica_exchange file has inherent energies only)
AnnealInput readAnneal(const std::string& path, EnergyKind kind = EnergyKind::Elastic, core::Index ensembleBlocks = 4);

/// What compare takes from one replica_exchange output of the canonical mode: the inherent-structure
/// ensemble P(ν) ∝ ∫_{B_ν} e^{−E/T} at every rung T, as an AnnealInput whose "leaves" are block
/// means of the quenched energies. The production after the file's measure.discard is cut into
/// `blocks` consecutive blocks; a block is one trunk (all rungs over the same stretch of time, so
/// it keeps the correlation the exchange makes between rungs) and each (block, rung) one leaf with
/// the mean E_IS of its converged quenches (both kinds of energy are E_IS: these states are minima).
/// annealingSteps = production replica-steps of the file (its cost).
/// @throws core::InputError naming the file: `program` ≠ replica_exchange, not the canonical mode,
///         fewer than 2 quenches per block at some rung, blocks < 2
AnnealInput readEnsemble(const std::string& path, core::Index blocks);

/// One quenched minimum of a replica_exchange run with measure.basins (its harmonic basin and stress).
struct EnsembleQuench {
    core::Index rung = 0;
    core::Index block = 0;          ///< the block of the production it falls in (readEnsemble's blocks)
    double energy = 0.0;      ///< E_IS [J]
    int kind = 0;             ///< core::edwards::BasinKind as a number (0 minimum)
    double logDetHessian = 0.0; ///< L, backbone ln det′H (H in N/m)
    core::Index modes = 0;
    core::Index rattlers = 0;
    double logCageVolume = 0.0; ///< Σ ln(v_cage / m³)
    double pressure = 0.0;    ///< [Pa]
    double shearStress = 0.0; ///< [Pa]
};

/// Every quench of a canonical replica_exchange file after its measure.discard, in the blocks of
/// readEnsemble (the same split, so that the flat measure and the ensemble curve share trunks).
struct EnsembleQuenches {
    std::string path;
    std::vector<double> temperatures; ///< of the rungs [J]
    double temperatureUnit = 0.0;     ///< [J]
    std::vector<double> meanEnergy;   ///< ⟨E⟩ of the sampled configurations at each rung (/results/E) [J]
    std::vector<EnsembleQuench> quenches;
};

/// Whether a replica_exchange file carries the basins of its quenches (measure.basins = 1).
bool hasBasinData(const std::string& path);

/// @throws core::InputError naming the file: not a canonical replica_exchange file, no basin data
///         (run with measure.basins = 1), or too few quenches for `blocks`
EnsembleQuenches readEnsembleQuenches(const std::string& path, core::Index blocks);

/// @throws core::InputError when two inputs differ in particle count or in φ (by more than 1e-3
///         absolute: the packing protocol stops within 1e-4 of its target)
void checkSameSystem(const std::vector<ShearInput>& shear, const std::vector<AnnealInput>& anneal);

} // namespace compare
