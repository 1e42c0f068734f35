// SPDX-License-Identifier: MIT
/// The convergence of a per-trunk curve E(T) between two protocols: per-T
/// differences with errors from the trunk scatter, a global statistic calibrated by resampling
/// whole trunks, and the rule "converged when two protocols ≥ 4× apart in cost agree within 2σ at
/// every T, and heating agrees with cooling".
#pragma once

#include "inputs.hpp"

#include "core/types.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace compare {

/// One protocol's sample on a common temperature grid: values[k][j] is the observable of trunk k
/// at temperature j (E_final(T*) of a ladder, or ⟨E_IS⟩(T) of one replica-exchange seed) [J];
/// NaN where trunk k has no value at j. Trunks must be independent (own seeds); the values of
/// one trunk at different temperatures may be correlated (leaves branching off one trunk).
struct TrunkTable {
    std::vector<std::vector<double>> values;
};

/// How the null distribution of the statistics is drawn (see testProtocols).
enum class Resampling {
    Permutation, ///< whole trunks moved between the protocols (the default: exact under exchangeability)
    Bootstrap,   ///< trunks of each protocol drawn with replacement from its centred rows, inflated by √(n/(n−1))
};

/// Settings of one two-protocol test.
struct ProtocolTestSettings {
    double tolerance = 2.0;       ///< the per-T rule: agreement when |z| ≤ tolerance [σ]
    double significance = 0.05;   ///< false-alarm rate α of the global statistic
    std::size_t replicas = 2000;  ///< resampling replicas
    std::uint64_t seed = 1;       ///< GSL mt19937 seed
    Resampling resampling = Resampling::Permutation;
};

/// The difference of the two protocols at one temperature.
struct TemperatureShift {
    double temperature = 0.0;      ///< T [J]
    core::Index trunksA = 0, trunksB = 0; ///< trunks with a value here
    double meanA = 0.0, meanB = 0.0;                 ///< means over the trunks [J]
    double errorA = 0.0, errorB = 0.0;               ///< sd/√k over the k trunks [J]; NaN for k < 2
    double difference = 0.0;                         ///< meanA − meanB [J]
    double standardError = 0.0;                      ///< √(errorA² + errorB²) [J]
    double z = std::numeric_limits<double>::quiet_NaN(); ///< difference/standardError [1]
    bool testable = false;         ///< both protocols have ≥ 2 trunks here
    bool within = false;           ///< testable and |z| ≤ tolerance
};

/// Everything testProtocols finds.
struct ProtocolTest {
    std::vector<TemperatureShift> shifts; ///< per temperature of the grid, in its order
    core::Index testable = 0;                   ///< temperatures with ≥ 2 trunks in each protocol
    bool complete = false;                ///< every temperature testable
    bool allWithin = false;               ///< the per-T rule: complete and |z| ≤ tolerance everywhere
    double maxAbsZ = 0.0;                 ///< max over testable T of |z| [1]
    double maxAbsZPValue = 1.0;           ///< its resampled p-value
    double sumZ = 0.0;                    ///< Σ z over testable T [1] (the drift that no single T resolves)
    double sumZPValue = 1.0;              ///< resampled p-value of |Σ z|
    double stoufferZ = std::numeric_limits<double>::quiet_NaN(); ///< Σz/√n, the old statistic: assumes independent T
    double pValue = 1.0;                  ///< the global statistic: min-p of the two above, resampled
    bool globalPass = true;               ///< pValue > significance
    /// ruleFalseAlarm[m−1]: the resampled probability, with no difference, that some |z| > tolerance
    /// among the first m testable temperatures (the per-T rule's false-alarm rate with m temperatures).
    std::vector<double> ruleFalseAlarm;
    /// The same from the single-T rates as if the temperatures were independent, 1 − Π(1 − p_j).
    std::vector<double> ruleFalseAlarmIfIndependent;
    /// Distinct splits of the trunks between the protocols (permutation: C(k_a + k_b, k_a), halved
    /// when k_a = k_b, as a split and its mirror give the same |statistics|); the smallest
    /// attainable p-value is about 1/distinctSplits, so a global test needs distinctSplits·α ≥ 1.
    double distinctSplits = std::numeric_limits<double>::infinity();
    std::size_t replicas = 0;
    ProtocolTestSettings settings;
};

/// Compares protocol a with protocol b on `temperature` (the columns of both tables).
/// Per T: z = (mean_a − mean_b)/√(SE_a² + SE_b²) over the trunks with a value there.
/// The global statistic is the min-p combination (Westfall–Young) of max_T |z| (sensitive to a
/// shift at one T, the simultaneous form of the per-T rule) and |Σ_T z| (sensitive to a drift of
/// one sign across T); its null distribution comes from resampling whole trunks, so it carries
/// the correlation between the temperatures of one trunk. Why this and not a χ²: see the .cpp.
/// @pre every row of a and b has temperature.size() entries (throws core::InputError)
ProtocolTest testProtocols(std::span<const double> temperature, const TrunkTable& a, const TrunkTable& b,
                           const ProtocolTestSettings& settings);

/// The decision of the rule.
enum class ConvergenceOutcome {
    Converged,      ///< agrees with a ≥ 4× cheaper protocol and with heating, per T and globally
    NotConverged,   ///< a difference was found (which one: `reason`)
    NotEstablished, ///< no difference found, but a part of the rule was not tested
};

/// "converged", "not converged" or "not established".
const char* nameOf(ConvergenceOutcome outcome);

/// The outcome with one sentence saying why.
struct ConvergenceVerdict {
    ConvergenceOutcome outcome = ConvergenceOutcome::NotEstablished;
    std::string reason;
};

/// The minimum cost ratio of the two protocols that the rule asks for [1].
inline constexpr double kMinimumCostRatio = 4.0;

/// The rule: converged only when `cheaper` (a protocol costRatio ≥ 4× cheaper) and `heating`
/// (the same T reached by heating) both agree, per T (allWithin) and globally (globalPass).
/// A null pointer is a part not tested. A found difference is NotConverged whatever else holds.
ConvergenceVerdict convergenceVerdict(const ProtocolTest* cheaper, double costRatio, const ProtocolTest* heating);

/// compare's use: the leaves of edwards_anneal ladders as a TrunkTable on `temperature` (T* equal
/// to a relative 1e-6). A trunk is the tree below one root path of a file (AnnealInput::leafTrunk).
/// @throws core::InputError when a trunk has two leaves at one T*
TrunkTable trunkTable(std::span<const AnnealInput> anneal, std::span<const double> temperature);

/// The annealing length of a protocol: MD steps of the segments that ramp T* or T_aux, per trunk.
/// Holds at fixed temperatures are equilibration (a ladder and its 4× shorter twin share the hold);
/// NaN when a file carries no schedule.
double annealingStepsPerTrunk(std::span<const AnnealInput> anneal);

/// The convergence check of compare: the ladder against a cheaper one and against heating.
struct ConvergenceAssessment {
    std::vector<double> temperature;   ///< the ladder's T* [J]
    std::optional<ProtocolTest> cheaper; ///< this ladder (a) against the cheaper one (b)
    std::optional<ProtocolTest> heating; ///< this ladder (a, cooling) against heating (b)
    double costRatio = std::numeric_limits<double>::quiet_NaN(); ///< annealing steps per trunk, this/cheaper
    double totalCostRatio = std::numeric_limits<double>::quiet_NaN(); ///< all MD steps per trunk, this/cheaper
    ConvergenceVerdict verdict;
};

/// Runs both tests that are possible (empty spans: not given) on the ladder's T*.
ConvergenceAssessment assessConvergence(std::span<const AnnealInput> ladder, std::span<const AnnealInput> cheaper,
                                        std::span<const AnnealInput> heating, const ProtocolTestSettings& settings);

} // namespace compare
