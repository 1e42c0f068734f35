// SPDX-License-Identifier: MIT
/// The annealed curve E_final(T*) from ladder leaves and its inversion: the compactivity X_E at which
/// E_final(X_E) = ⟨E⟩_shear (physics.md §6.3 (iv)).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace compare {

/// The end of one annealing leaf (edwards_anneal /results/paths/<name>).
struct Leaf {
    std::string name;   ///< path name
    double tStar;       ///< T* [J]
    double energyFinal; ///< E_final at T_aux → 0 [J]
    bool isMinimum;     ///< the end state is a minimum of E (force-balanced, no negative mode)
    std::string endState; ///< its class (core/edwards/end_state.hpp): minimum, saddle, quasi-stationary, near-stationary, unresolved
};

/// The leaves of one T*: their mean E_final and its standard error over the independent seeds.
struct LadderPoint {
    double tStar;                 ///< T* [J]
    double energyMean;            ///< mean E_final over the seeds [J]
    double energyError;           ///< sd/√k over the k seeds [J]; NaN for k = 1
    std::vector<double> energies; ///< E_final of every seed [J]
};

/// Groups leaves by T* (equal to a relative 1e-6, the precision of the schedule numbers) in
/// increasing T*.
std::vector<LadderPoint> groupByTemperature(std::span<const Leaf> leaves);

/// E_final as a function of T*, interpolated in ln T* through the ladder means (the ladder is
/// geometric in T*). GSL's Steffen interpolant when the means are strictly monotonic (it keeps
/// them monotonic and needs ≥ 3 points), otherwise linear.
class EnergyCurve {
public:
    /// @pre tStar strictly increasing and positive, same length as energy, ≥ 2 points
    ///      (throws core::InputError)
    EnergyCurve(std::vector<double> tStar, std::vector<double> energy);

    /// E_final(T*) [J]. @pre T* inside [front, back] of the ladder
    double operator()(double tStar) const;
    /// "steffen" or "linear".
    const char* method() const noexcept { return steffen_ ? "steffen" : "linear"; }
    double minTemperature() const noexcept { return tStar_.front(); }
    double maxTemperature() const noexcept { return tStar_.back(); }

    /// The compactivity X_E: the smallest T* with E_final(T*) = energy, by Brent's method (GSL)
    /// on the first bracketing interval of the nodes; none when `energy` is outside the curve's range.
    std::optional<double> inverse(double energy) const;

private:
    std::vector<double> tStar_;
    std::vector<double> logTStar_;
    std::vector<double> energy_;
    bool steffen_ = false;
};

/// The curve through the means of `ladder`. @pre ≥ 2 points
EnergyCurve energyCurve(std::span<const LadderPoint> ladder);

} // namespace compare
