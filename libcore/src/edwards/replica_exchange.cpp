// SPDX-License-Identifier: MIT
/// Replica exchange: the ladder's bookkeeping and the Hertz-packing replicas.
#include "core/edwards/replica_exchange.hpp"

#include <limits>
#include <sstream>

namespace core::edwards {

ExchangeLadder::ExchangeLadder(std::vector<double> temperatures, std::uint64_t runSeed)
    : temperatures_(std::move(temperatures)), acceptance_(runSeed, random::StreamId::ReplicaSwap)
{
    if (temperatures_.size() < 2)
        throw InputError("replica exchange: the ladder has " + std::to_string(temperatures_.size()) +
                         " temperature(s); it needs at least 2");
    for (std::size_t k = 0; k < temperatures_.size(); ++k) {
        std::ostringstream msg;
        if (!(temperatures_[k] > 0.0) || !std::isfinite(temperatures_[k])) {
            msg << "replica exchange: temperature " << k << " of the ladder is " << temperatures_[k] << " J; it must be finite and > 0";
            throw InputError(msg.str());
        }
        if (k > 0 && !(temperatures_[k] > temperatures_[k - 1])) {
            msg << "replica exchange: the ladder is not strictly increasing at " << k << " (" << temperatures_[k - 1] << ", "
                << temperatures_[k] << " J)";
            throw InputError(msg.str());
        }
    }
    const std::size_t n = temperatures_.size();
    for (std::size_t k = 0; k < n; ++k) {
        replicaAt_.push_back(static_cast<Index>(k));
        rungOf_.push_back(static_cast<Index>(k));
    }
    attempts_.assign(n - 1, 0);
    accepts_.assign(n - 1, 0);
    lastEnd_.assign(n, -1);
    updateRoundTrips();
}

double ExchangeLadder::acceptanceRate(Index pair) const
{
    const Index a = attempts(pair);
    return a > 0 ? static_cast<double>(accepts(pair)) / static_cast<double>(a) : std::numeric_limits<double>::quiet_NaN();
}

void ExchangeLadder::updateRoundTrips()
{
    const Index top = size() - 1;
    for (std::size_t r = 0; r < rungOf_.size(); ++r) {
        if (rungOf_[r] == 0) {
            if (lastEnd_[r] == 1) ++roundTrips_;
            lastEnd_[r] = 0;
        } else if (rungOf_[r] == top) {
            lastEnd_[r] = 1;
        }
    }
}

ExchangeLadder::State ExchangeLadder::state() const
{
    return {replicaAt_, attempts_, accepts_, lastEnd_, roundTrips_, round_, acceptance_.state()};
}

void ExchangeLadder::restore(const State& s)
{
    const std::size_t n = temperatures_.size();
    if (s.replicaAt.size() != n || s.attempts.size() != n - 1 || s.accepts.size() != n - 1 || s.lastEnd.size() != n)
        throw InputError("replica exchange: a ladder state for " + std::to_string(s.replicaAt.size()) +
                         " rungs does not fit a ladder of " + std::to_string(n));
    replicaAt_ = s.replicaAt;
    for (std::size_t k = 0; k < n; ++k) {
        const Index r = replicaAt_[k];
        if (r < 0 || r >= static_cast<Index>(n)) throw InputError("replica exchange: ladder state names replica " + std::to_string(r));
        rungOf_[static_cast<std::size_t>(r)] = static_cast<Index>(k);
    }
    attempts_ = s.attempts;
    accepts_ = s.accepts;
    lastEnd_ = s.lastEnd;
    roundTrips_ = s.roundTrips;
    round_ = s.round;
    acceptance_.setState(s.acceptance);
}

void EdwardsReplica::moveToTemperature(double t)
{
    const double old = sampler_.tAux();
    sampler_.particles().velocity *= std::sqrt(t / old);
    if (mode_ == ExchangeMode::Canonical) {
        sampler_.setTemperatures(t, t);
    } else {
        sampler_.setTemperatures(sampler_.tStar(), t);
        sampler_.recheckTimeStep();
    }
}

std::uint64_t replicaNoiseSeed(std::uint64_t runSeed, Index replica)
{
    std::uint64_t z = runSeed ^ (0xD1B54A32D192ED03ULL * (static_cast<std::uint64_t>(replica) + 1));
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::vector<EdwardsReplica> makeEdwardsReplicas(const SimulationState& start, const contact::Hertz& hertz,
                                                SamplerParams params, ExchangeMode mode, double tStar,
                                                const std::vector<double>& temperatures, std::uint64_t runSeed)
{
    if (mode == ExchangeMode::Canonical) params.jammedCoefficient = 0.0;
    std::vector<EdwardsReplica> out;
    out.reserve(temperatures.size());
    for (std::size_t r = 0; r < temperatures.size(); ++r) {
        const double t = temperatures[r];
        EdwardsSampler s(start.particles, start.box, hertz, params, mode == ExchangeMode::Canonical ? t : tStar, t);
        s.setNoiseSeed(replicaNoiseSeed(runSeed, static_cast<Index>(r)));
        out.emplace_back(std::move(s), mode);
    }
    return out;
}

} // namespace core::edwards
