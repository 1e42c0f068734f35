// SPDX-License-Identifier: MIT
/// The two-basin canonical-occupation check shared by the physics test and its slower validation
/// twin: replica exchange against the closed form, and plain Langevin at the lowest T as the
/// negative control.
#pragma once

#include "walker_replica.hpp"

#include "core/edwards/replica_exchange.hpp"
#include "core/observe/block_average.hpp"

#include <cmath>
#include <vector>

namespace test {

struct TwoBasinResult {
    double exact = 0.0;            ///< closed-form P(right) at the lowest T
    double exchange = 0.0;         ///< measured by replica exchange at rung 0
    double exchangeError = 0.0;    ///< its blocking standard error
    bool exchangePlateau = false;
    double plain = 0.0;            ///< plain Langevin at the lowest T, same steps, same start
    core::Index plainCrossings = 0;
    core::Index roundTrips = 0;
    double minAcceptance = 1.0;
    double barrierOverTMin = 0.0;
};

/// Every replica starts in the right (metastable) basin at x_R; the ladder is geometric from
/// T_min = barrier/22 to T_max = 1 (the barrier is 0.90, so T_max crosses freely), 8 rungs.
/// Δt = 0.2/ω_max (ω_max = √k_R), γ = 1, swaps every 10 steps, rung 0 sampled every 10 steps.
inline TwoBasinResult runTwoBasins(core::Index steps, std::uint64_t seed)
{
    using Replica = WalkerReplica<TwoBasins>;
    const TwoBasins model;
    constexpr int kRungs = 8;
    const double tMin = model.barrier() / 22.0, tMax = 1.0;
    std::vector<double> ladder;
    for (int k = 0; k < kRungs; ++k) ladder.push_back(tMin * std::pow(tMax / tMin, k / (kRungs - 1.0)));
    const double dt = 0.2 / std::sqrt(model.kRight);
    core::ParticleSystem start = walkers(1, TwoBasins::kBox);
    start.position(0, 0) += model.xRight;
    const core::Box box(core::Vec3::Constant(TwoBasins::kBox));
    std::vector<Replica> replicas;
    for (int k = 0; k < kRungs; ++k)
        replicas.emplace_back(model, start, box, ladder[static_cast<std::size_t>(k)], dt, 1.0,
                              core::edwards::replicaNoiseSeed(seed, k));
    core::edwards::ReplicaExchange<Replica> exchange(std::move(replicas), core::edwards::ExchangeLadder(ladder, seed), 10);
    Replica plain(model, start, box, tMin, dt, 1.0, core::edwards::replicaNoiseSeed(seed, 99));

    std::vector<double> right;
    right.reserve(static_cast<std::size_t>(steps / 10));
    const double xs = model.crossing();
    bool plainRight = true;
    TwoBasinResult out;
    double plainSum = 0.0;
    for (core::Index s = 1; s <= steps; ++s) {
        exchange.step();
        plain.step();
        if (s % 10) continue;
        right.push_back(model.x(exchange.atRung(0).particles()) > xs ? 1.0 : 0.0);
        const bool nowRight = model.x(plain.particles()) > xs;
        if (nowRight != plainRight) ++out.plainCrossings;
        plainRight = nowRight;
        plainSum += nowRight ? 1.0 : 0.0;
    }
    const core::observe::CorrelatedEstimate e = core::observe::correlatedEstimate(right);
    out.exact = model.rightOccupation(tMin);
    out.exchange = e.estimate.mean;
    out.exchangeError = e.estimate.standardError;
    out.exchangePlateau = e.plateau;
    out.plain = plainSum / static_cast<double>(right.size());
    out.roundTrips = exchange.ladder().roundTrips();
    for (core::Index k = 0; k + 1 < kRungs; ++k) out.minAcceptance = std::min(out.minAcceptance, exchange.ladder().acceptanceRate(k));
    out.barrierOverTMin = model.barrier() / tMin;
    return out;
}

} // namespace test
