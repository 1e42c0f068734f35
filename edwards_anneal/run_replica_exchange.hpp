// SPDX-License-Identifier: MIT
/// runReplicaExchange: the stages of replica_exchange.
#pragma once

#include "replica_config.hpp"

namespace edwards_anneal {

/// Version of replica_exchange's output layout; readers refuse others.
inline constexpr int kReplicaSchemaVersion = 1;

/// Runs (or, with config.resume, continues) one replica-exchange run and writes config.out.
/// @return the process exit code (0)
/// @throws core::InputError for bad inputs and a ladder without overlap (nothing is left at config.out)
int runReplicaExchange(const ReplicaConfig& config);

} // namespace edwards_anneal
