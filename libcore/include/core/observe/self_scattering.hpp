// SPDX-License-Identifier: MIT
/// Self-intermediate scattering function along z with multiple time origins, and S(k_z).
#pragma once

#include "core/particle_system.hpp"
#include "core/state_archive.hpp"

#include <deque>

namespace core::observe {

/// Wavenumbers k = 2πn/L_z commensurate with the box (physics.md §1.5b): a cosine perturbation of
/// any other k is discontinuous across the z faces.
inline double commensurateWavenumber(int n, double boxLengthZ) { return 2.0 * 3.141592653589793 * n / boxLengthZ; }

/// Static structure factor along z, S(k) = (1/N)|Σ_j e^{i k z_j}|², of the selected particles.
double structureFactorZ(const ParticleSystem& particles, double wavenumber, int species = -1);

/// The n in 1..nMax whose k = 2πn/L_z maximises S(k) averaged over `samples` configurations
/// (the caller passes the samples' unwrapped z as columns).
int structureFactorPeak(const Eigen::MatrixXd& zSamples, double boxLengthZ, int nMax);

/// F_s(k, t) = ⟨(1/N) Σ cos(k Δz_i)⟩ over time origins every `originStride` samples, per lag
/// 0..maxLag, with cos kΔz = cos kz cos kz₀ + sin kz sin kz₀, so only cos and sin of each kept
/// origin are stored (z may be wrapped: k is commensurate). With `species`, also per species.
class SelfScattering {
public:
    SelfScattering(double wavenumber, Index maxLag, Index originStride, Eigen::VectorXi species = {});
    void add(const Eigen::VectorXd& z);
    /// F_s of `species` (kAll, or kSmall / kLarge when species were given).
    Eigen::VectorXd mean(int species = -1) const;
    Index origins(Index lag) const { return count_[lag]; }
    double wavenumber() const { return k_; }

    /// Checkpoints the stored origins and sums under `prefix`; load() restores them.
    void save(StateArchive& archive, const std::string& prefix) const;
    void load(const StateArchive& archive, const std::string& prefix);

private:
    double k_;
    Index maxLag_;
    Index stride_;
    Eigen::VectorXi species_;
    Index samples_ = 0;
    struct Origin {
        Eigen::VectorXd cosine, sine;
        Index start;
    };
    std::deque<Origin> origins_;
    Eigen::MatrixXd sum_; ///< lag × (all, small, large): Σ over origins of the species mean
    Eigen::Matrix<Index, Eigen::Dynamic, 1> count_;
};

} // namespace core::observe
