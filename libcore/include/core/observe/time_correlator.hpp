// SPDX-License-Identifier: MIT
/// DisplacementCorrelator: multiple-time-origin averages of weighted displacement moments (MSD, AD).
#pragma once

#include "core/state_archive.hpp"
#include "core/types.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace core::observe {

/// One quantity accumulated by a DisplacementCorrelator, C(ℓ) = ⟨Σ_i weight_i Δx_i(ℓ)^power⟩ over
/// time origins, with Δx_i(ℓ) = x_i(t0 + ℓ) − x_i(t0). Examples (physics.md §5.1): the MSD of one
/// species is power 2 with weight mask_i/N_species; the mobility's average displacement AD is
/// power 1 with weight ε_i/N.
struct Channel {
    std::string name;       ///< label, unique within one correlator (e.g. "msd_z_large")
    Eigen::VectorXd weight; ///< per-particle weight, size nParticles [dimensionless or 1/count]
    int power = 2;          ///< exponent of the displacement: 1 or 2
};

/// Multiple-time-origin ("window average") correlator of one unwrapped coordinate of N particles.
/// Samples arrive at a fixed interval; origins are the samples t0 = k·originStride, k = 0, 1, …;
/// every channel accumulates, for each lag ℓ = 0..maxLag (in samples: the caller multiplies by the
/// sampling interval), the mean over origins with t0 + ℓ already sampled. Results are in
/// [weight]·[length]^power.
///
/// Only the origins still needed are stored (a ring of maxLag/originStride + 1 vectors), and each
/// sample costs O(channels · N · maxLag/originStride).
///
/// Error bars. Overlapping windows are correlated, so the standard error comes from contiguous,
/// non-overlapping groups ("blocks") of origins. Origins are grouped in chunks of c consecutive
/// origins, c being the smallest power of two with K ≤ 2·originBlocks·c, where K is the number of
/// origins so far (chunks are merged pairwise as the run grows, so once K > 2·originBlocks there
/// are between originBlocks and 2·originBlocks chunks). For lag ℓ the blocks are the chunks whose
/// c origins have ALL completed lag ℓ, and standardError(ℓ) = sd(block means)/sqrt(blocks). Adjacent
/// blocks still share about ℓ samples at their boundary, so the error is trustworthy only when
/// originsPerBlock()·originStride ≫ maxLag + correlation time, i.e. for runs much longer than
/// 2·originBlocks·maxLag samples. mean() uses every completed origin, including those in
/// incomplete chunks.
class DisplacementCorrelator {
public:
    /// Default number of origin blocks for the standard error (at least this many, at most twice).
    static constexpr Index kDefaultOriginBlocks = 16;

    /// @pre nParticles ≥ 1, maxLag ≥ 1 [samples], originStride ≥ 1 [samples], originBlocks ≥ 2,
    /// channels non-empty with unique names, weight.size() == nParticles and power ∈ {1, 2};
    /// throws InputError otherwise.
    DisplacementCorrelator(Index nParticles, Index maxLag, Index originStride,
                           std::vector<Channel> channels,
                           Index originBlocks = kDefaultOriginBlocks);

    /// Appends the next sample: the unwrapped coordinate of every particle [length].
    /// @pre x.size() == nParticles (throws InputError otherwise).
    void add(const Eigen::VectorXd& x);

    /// Mean over completed origins of channel c, indexed by lag 0..maxLag; NaN where origins(ℓ) = 0.
    Eigen::VectorXd mean(Index channel) const;

    /// Standard error of mean(channel) from the origin blocks (see the class comment); NaN where
    /// fewer than 2 blocks have completed the lag.
    Eigen::VectorXd standardError(Index channel) const;

    /// Number of origins that have completed lag ℓ. @pre 0 ≤ lag ≤ maxLag.
    Index origins(Index lag) const;

    /// Position of the channel called name in channels(); throws InputError if there is none.
    Index channelIndex(std::string_view name) const;

    /// The channels, in the order given to the constructor (their positions are channel indices).
    const std::vector<Channel>& channels() const noexcept { return channels_; }
    /// Number of particles N per sample.
    Index particleCount() const noexcept { return nParticles_; }
    /// Largest lag [samples].
    Index maxLag() const noexcept { return maxLag_; }
    /// Samples between consecutive time origins.
    Index originStride() const noexcept { return originStride_; }
    /// Samples added so far.
    Index sampleCount() const noexcept { return samples_; }
    /// Minimum number of origin blocks requested at construction.
    Index originBlocks() const noexcept { return originBlocks_; }
    /// Current number c of consecutive origins per block (a power of two).
    Index originsPerBlock() const noexcept { return chunkSize_; }

    /// Saves the running state (stored origins, sums, counts) under `prefix` for a checkpoint.
    void save(StateArchive& archive, const std::string& prefix) const;
    /// Restores what save() wrote into a correlator constructed with the same arguments.
    /// @throws InputError when the saved shapes do not match
    void load(const StateArchive& archive, const std::string& prefix);

private:
    using IndexMatrix = Eigen::Matrix<Index, Eigen::Dynamic, Eigen::Dynamic>;

    void checkChannel(Index channel) const;
    void mergeChunks();

    Index nParticles_;
    Index maxLag_;
    Index originStride_;
    Index originBlocks_;
    std::vector<Channel> channels_;
    bool needsSquares_ = false;

    Index ringSize_;       // maxLag/originStride + 1 stored origins
    Eigen::MatrixXd ring_; // nParticles × ringSize_; origin k lives in column k mod ringSize_
    Index samples_ = 0;
    Index chunkSize_ = 1;

    std::vector<Eigen::MatrixXd> sums_; // per channel: (maxLag+1) × 2·originBlocks chunk sums
    IndexMatrix counts_;                // (maxLag+1) × 2·originBlocks origins per chunk and lag
    Eigen::VectorXd displacement_;      // scratch, nParticles
    Eigen::VectorXd squared_;           // scratch, nParticles
};

} // namespace core::observe
