// SPDX-License-Identifier: MIT
/// RandomStream: GSL mt19937 streams seeded per component.
#include "core/random/random_stream.hpp"

#include "core/types.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cstring>

namespace core::random {

struct RandomStream::Impl {
    gsl_rng* rng = nullptr;
    ~Impl() { gsl_rng_free(rng); }
};

unsigned long RandomStream::mixedSeed(std::uint64_t runSeed, StreamId id)
{
    // SplitMix64 finaliser over (seed, id): nearby seeds and ids give unrelated streams.
    std::uint64_t z = runSeed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(id) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    const unsigned long seed = static_cast<unsigned long>(z & 0xFFFFFFFFULL);
    return seed == 0 ? 1UL : seed; // mt19937 treats 0 as "default seed"
}

RandomStream::RandomStream(std::uint64_t runSeed, StreamId id) : impl_(std::make_unique<Impl>())
{
    impl_->rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(impl_->rng, mixedSeed(runSeed, id));
}

RandomStream::~RandomStream() = default;
RandomStream::RandomStream(RandomStream&&) noexcept = default;
RandomStream& RandomStream::operator=(RandomStream&&) noexcept = default;

double RandomStream::uniform() { return gsl_rng_uniform(impl_->rng); }

double RandomStream::gaussian(double sigma) { return gsl_ran_gaussian_ziggurat(impl_->rng, sigma); }

std::uint64_t RandomStream::uniformInt(std::uint64_t n)
{
    return gsl_rng_uniform_int(impl_->rng, static_cast<unsigned long>(n));
}

std::vector<unsigned char> RandomStream::state() const
{
    const std::size_t n = gsl_rng_size(impl_->rng);
    std::vector<unsigned char> bytes(n);
    std::memcpy(bytes.data(), gsl_rng_state(impl_->rng), n);
    return bytes;
}

void RandomStream::setState(const std::vector<unsigned char>& bytes)
{
    if (bytes.size() != gsl_rng_size(impl_->rng))
        throw InputError("random stream state has " + std::to_string(bytes.size()) +
                         " bytes; the generator needs " +
                         std::to_string(gsl_rng_size(impl_->rng)));
    std::memcpy(gsl_rng_state(impl_->rng), bytes.data(), bytes.size());
}

} // namespace core::random
