// SPDX-License-Identifier: MIT
/// RandomStream: one seeded GSL generator per stochastic component.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace core::random {

/// Registry of stream identifiers: every stochastic component draws from its own stream, seeded
/// from (run seed, stream id), so that no two components can correlate (HOOMD RNGIdentifiers).
enum class StreamId : std::uint32_t {
    Insertion = 1,   ///< random placement of spheres
    InitialVelocity, ///< thermal initial velocities
    Langevin,        ///< BAOAB O-step noise
    Charges,         ///< ±1 charges of the mobility probe
    ReplicaSwap,     ///< acceptance draws of replica-exchange swaps
    StationaryStarts, ///< random starts of the stationary-point enumeration
    Metropolis,      ///< trial moves and acceptance draws of the Metropolis reference sampler
    Bootstrap,       ///< resampling of independent blocks for error bars
    BasinSampling,   ///< momenta and acceptance draws of the basin-restricted sampler
    Test = 99,       ///< reserved for tests
};

/// RAII wrapper of a gsl_rng (mt19937) seeded from mix(runSeed, id).
/// The full generator state can be saved and restored for bit-identical restarts.
class RandomStream {
public:
    RandomStream(std::uint64_t runSeed, StreamId id);
    ~RandomStream();
    RandomStream(RandomStream&&) noexcept;
    RandomStream& operator=(RandomStream&&) noexcept;
    RandomStream(const RandomStream&) = delete;
    RandomStream& operator=(const RandomStream&) = delete;

    /// Uniform deviate in [0, 1).
    double uniform();
    /// Gaussian deviate with standard deviation sigma (Ziggurat).
    double gaussian(double sigma = 1.0);
    /// Uniform integer in [0, n).
    std::uint64_t uniformInt(std::uint64_t n);

    /// Raw generator state, for checkpoints.
    std::vector<unsigned char> state() const;
    /// Restores a state written by state(); throws InputError on a size mismatch.
    void setState(const std::vector<unsigned char>& bytes);

    /// The 32-bit seed given to GSL: a SplitMix64 mix of the run seed and the stream id.
    static unsigned long mixedSeed(std::uint64_t runSeed, StreamId id);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace core::random
