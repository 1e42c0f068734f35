// SPDX-License-Identifier: MIT
/// Per-contact tangential history that survives neighbour-list rebuilds.
#pragma once

#include "core/neighbor/neighbor_list.hpp"

#include <type_traits>
#include <vector>

namespace core::contact {

/// The contact store of a law without history: an empty type, nothing stored, nothing copied.
struct NoHistoryStore {
    void remap(const std::vector<neighbor::Pair>&, const std::vector<neighbor::Pair>&) {}
    std::size_t size() const { return 0; }
};

/// History per unordered pair (i < j); the stored orientation is always "i relative to j".
///
/// Entries are kept in the slots of the current neighbour list for speed (no lookup in the pair
/// loop); when the list is rebuilt, remap() carries every entry over to its pair's new slot by a
/// merge of the two sorted lists, so history belongs to the pair and not to the slot. Every pair in
/// contact is within the new list's range, so no contact loses its history.
template <class History>
class PairHistoryStore {
public:
    History& operator[](std::size_t slot) { return slots_[slot]; }
    const History& operator[](std::size_t slot) const { return slots_[slot]; }
    std::size_t size() const { return slots_.size(); }
    /// All slots, aligned with the neighbour list's pairs (for checkpoints).
    const std::vector<History>& slots() const { return slots_; }
    void restore(std::vector<History> slots) { slots_ = std::move(slots); }

    /// Carries the history of every pair from `oldPairs`' slots to `newPairs`' slots; pairs not in
    /// the new list are dropped and new pairs start from a default (zero) history.
    /// @pre both lists sorted by (i, j)
    void remap(const std::vector<neighbor::Pair>& oldPairs, const std::vector<neighbor::Pair>& newPairs)
    {
        std::vector<History> moved(newPairs.size());
        std::size_t a = 0;
        for (std::size_t b = 0; b < newPairs.size() && a < oldPairs.size(); ++b) {
            while (a < oldPairs.size() && oldPairs[a] < newPairs[b]) ++a;
            if (a < oldPairs.size() && oldPairs[a] == newPairs[b]) moved[b] = slots_[a];
        }
        slots_ = std::move(moved);
    }

private:
    std::vector<History> slots_;
};

/// The store a law needs: empty when the law has no history (style.md rule 4).
template <class Law>
using ContactStoreFor = std::conditional_t<Law::hasHistory, PairHistoryStore<typename Law::History>,
                                           NoHistoryStore>;

} // namespace core::contact
