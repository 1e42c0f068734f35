// SPDX-License-Identifier: MIT
/// EinsteinMeasurement: MSD and average displacement along z per species, and T_eff = D_z/χ_z.
#pragma once

#include "core/observe/time_correlator.hpp"
#include "core/particle_system.hpp"

#include <optional>
#include <string>

namespace core::observe {

/// Diffusion, mobility and effective temperature of one species (physics.md §5.1).
struct EinsteinEstimate {
    double diffusion = 0.0;        ///< D_z = ½ d MSD/dt [m²/s]
    double diffusionError = 0.0;
    double mobility = 0.0;         ///< χ_z = (1/f) d AD/dt [s/kg]; NaN without a probe force
    double mobilityError = 0.0;
    double temperature = 0.0;      ///< T_eff = D_z/χ_z [J]; NaN without a probe force
    double temperatureError = 0.0; ///< delta method with the block covariance of D_z and χ_z
    double fitFrom = 0.0;          ///< fit window [s]
    double fitTo = 0.0;
    Index blocks = 0;              ///< independent time blocks behind the errors (0: fit errors, a lower bound)
};

/// Curves of one species against the lag time, for the parametric MSD–AD plot.
struct EinsteinCurves {
    Eigen::VectorXd lagTime;       ///< [s]
    Eigen::VectorXd msd, msdError; ///< ⟨Δz²⟩ [m²] (drift removed within each charge group)
    Eigen::VectorXd ad, adError;   ///< ⟨ε Δz⟩ [m]; empty without a probe force
};

/// Multiple-time-origin ("window average") MSD and AD of the unwrapped vorticity coordinate,
/// per species (all, large, small). With a probe force f ε_i ẑ on from the start (the paper's
/// protocol), the MSD is the variance of Δz within each (species, charge) group, which removes the
/// O(f²t²) drift of each (physics.md §5.1; the two species drift at different f χ_s), and
/// AD = ⟨ε Δz⟩ → χ_z f t.
class EinsteinMeasurement {
public:
    /// @param charge ε_i (empty: no probe force); @param force f [N]
    /// @param maxLag longest lag in samples; @param originStride samples between time origins
    /// @param samplesPerBlock length of the independent time blocks of the error estimate
    ///        (0: none; then the errors are the fit errors, a lower bound); should be ≥ 2 maxLag
    EinsteinMeasurement(const ParticleSystem& particles, const Eigen::VectorXd& charge, double force,
                        Index maxLag, Index originStride, Index samplesPerBlock = 0);

    /// Adds one sample of the current state (z unwrapped with the image counts).
    void add(const ParticleSystem& particles, double boxLengthZ);

    /// @param species kAll (−1), kSmall or kLarge; @param sampleTime time between samples [s]
    EinsteinCurves curves(int species, double sampleTime) const;
    /// Fits the long-time slopes on lags in [fitFrom·maxLag, maxLag] of the whole run; the errors
    /// are the spread of the same fits in each complete time block (standard error of the mean).
    EinsteinEstimate estimate(int species, double sampleTime, double fitFrom) const;

    /// The second estimate of T_eff: the slope of the parametric MSD-against-AD curve on the lags
    /// of the fit window, MSD = (2 T_eff/f)·AD + c (the paper's figure). Its error is the spread
    /// of the same fit over the time blocks (or the fit error, a lower bound, without blocks).
    /// @return {T_eff, error} [J]; @pre a probe force
    std::pair<double, double> parametricTemperature(int species, double sampleTime, double fitFrom) const;

    bool hasProbe() const { return force_ != 0.0; }
    Index samples() const { return correlator_.sampleCount(); }

    /// Checkpoints the correlators of the whole run and of each time block under `prefix`.
    void save(StateArchive& archive, const std::string& prefix) const;
    /// Restores what save() wrote into a measurement constructed with the same arguments.
    void load(const StateArchive& archive, const std::string& prefix);

private:
    struct Layout;
    EinsteinMeasurement(Layout layout, Index nParticles, double force, Index maxLag, Index originStride,
                        Index samplesPerBlock);
    EinsteinCurves curvesOf(const DisplacementCorrelator& correlator, int species, double sampleTime) const;
    /// D_z and χ_z of one correlator (no errors).
    std::pair<double, double> slopes(const DisplacementCorrelator& correlator, int species, double sampleTime,
                                     double fitFrom) const;

    /// Channels per (species, charge group): indices of the power-1 and power-2 channels and the
    /// group's share of its species.
    struct Group {
        int species;
        double charge;
        double share;
        Index linear;
        Index square;
    };
    std::vector<Group> groups_;
    std::vector<Channel> channels_;
    DisplacementCorrelator correlator_;
    std::vector<DisplacementCorrelator> blocks_;
    double force_;
    Index maxLag_;
    Index originStride_;
    Index samplesPerBlock_;
};

} // namespace core::observe
