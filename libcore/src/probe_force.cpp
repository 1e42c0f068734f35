// SPDX-License-Identifier: MIT
/// Balanced random charges of the mobility probe.
#include "core/probe_force.hpp"

#include "core/random/random_stream.hpp"

#include <algorithm>
#include <vector>

namespace core {

Eigen::VectorXd balancedCharges(const Eigen::VectorXi& species, std::uint64_t seed)
{
    random::RandomStream rng(seed, random::StreamId::Charges);
    Eigen::VectorXd charge = Eigen::VectorXd::Zero(species.size());
    for (const int s : {kSmall, kLarge}) {
        std::vector<Index> members;
        for (Index p = 0; p < species.size(); ++p)
            if (species[p] == s) members.push_back(p);
        // Fisher–Yates shuffle from our own stream (std::shuffle's draws are not portable).
        for (std::size_t k = members.size(); k > 1; --k)
            std::swap(members[k - 1], members[static_cast<std::size_t>(rng.uniformInt(k))]);
        const std::size_t half = members.size() / 2;
        for (std::size_t k = 0; k < 2 * half; ++k) charge[members[k]] = k < half ? 1.0 : -1.0;
    }
    return charge;
}

} // namespace core
