#include "evmc/core/cell_map.h"

namespace evmc::core {

void CellMap::rehash(std::size_t capacity)
{
    std::vector<Entry> old = std::move(entries_);
    entries_.assign(capacity, Entry{});
    mask_ = capacity - 1;
    for (const Entry& e : old) {
        if (e.value == kNone) continue;
        std::size_t i = slot(e.key);
        while (entries_[i].value != kNone) i = (i + 1) & mask_;
        entries_[i] = e;
    }
}

void CellMap::set(const Vec3i& c, int value)
{
    const std::uint64_t k = key(c);
    std::size_t i = slot(k);
    for (;; i = (i + 1) & mask_) {
        Entry& e = entries_[i];
        if (e.value == kNone) break;
        if (e.key == k) {
            e.value = value;
            return;
        }
    }
    if ((size_ + 1) * 2 > entries_.size()) {
        rehash(entries_.size() * 2);
        i = slot(k);
        while (entries_[i].value != kNone) i = (i + 1) & mask_;
    }
    entries_[i] = {k, value};
    ++size_;
}

void CellMap::erase(const Vec3i& c)
{
    const std::uint64_t k = key(c);
    std::size_t i = slot(k);
    for (;; i = (i + 1) & mask_) {
        if (entries_[i].value == kNone) return;
        if (entries_[i].key == k) break;
    }
    // Backward-shift deletion keeps probe sequences intact without tombstones.
    std::size_t hole = i;
    for (std::size_t j = (hole + 1) & mask_; entries_[j].value != kNone; j = (j + 1) & mask_) {
        const std::size_t home = slot(entries_[j].key);
        const bool movable = (hole <= j) ? (home <= hole || home > j) : (home <= hole && home > j);
        if (movable) {
            entries_[hole] = entries_[j];
            hole = j;
        }
    }
    entries_[hole] = Entry{};
    --size_;
}

} // namespace evmc::core
