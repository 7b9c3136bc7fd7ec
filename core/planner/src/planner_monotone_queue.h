// The queue of the planner's Dijkstra searches (TripSearch::run(), Constructive::reverseSearch()):
// (cost, cell) pairs taken smallest first, ties by the smaller cell, the order
// std::priority_queue<std::pair<int, int>, ..., std::greater<>> gives, so the searches reach the
// same cells by the same ways. Their pushes are never below the last pair taken (every move costs
// more than nothing), which lets a radix heap keep them: a pair goes to the bucket of the highest
// bit in which it differs from the last one taken, and only the lowest non-empty bucket is ever
// sorted out, by that bit and below. The binary heap's sifting was two fifths of the beam search's
// own processor time in the shortening of a hull problem (session 22).
#pragma once

#include <array>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace evmc::core::planner_detail {

class MonotoneQueue {
public:
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    // Empties the queue, keeping the buckets' memory (a search per cube trip).
    void clear()
    {
        for (std::size_t b = 0; b <= top_; ++b) buckets_[b].clear();
        top_ = 0;
        size_ = 0;
        last_ = 0;
    }
    // cost and cell >= 0, and (cost, cell) no smaller than the last pair taken (the asserts do
    // not run in Release builds, where a smaller pair would silently be taken out of order).
    void push(int cost, int cell)
    {
        assert(cost >= 0 && cell >= 0);
        const std::uint64_t k = key(cost, cell);
        assert(k >= last_);
        const std::size_t b = bucketOf(k);
        buckets_[b].push_back(k);
        if (b > top_) top_ = b;
        ++size_;
    }
    // Takes the smallest pair (the queue must not be empty).
    std::pair<int, int> take()
    {
        assert(size_ > 0);
        if (buckets_[0].empty()) {
            std::size_t b = 1;
            while (buckets_[b].empty()) ++b;
            std::vector<std::uint64_t>& from = buckets_[b];
            std::uint64_t least = from.front();
            for (std::uint64_t k : from) least = k < least ? k : least;
            last_ = least;
            // Each pair differs from the new last one only below bit b - 1: into a bucket below b.
            for (std::uint64_t k : from) buckets_[bucketOf(k)].push_back(k);
            from.clear();
        }
        buckets_[0].pop_back();
        --size_;
        return {static_cast<int>(last_ >> 32), static_cast<int>(last_ & 0xffffffffu)};
    }

private:
    static std::uint64_t key(int cost, int cell)
    {
        return (static_cast<std::uint64_t>(cost) << 32) | static_cast<std::uint32_t>(cell);
    }
    // 0 for the last pair taken itself, else one more than the highest bit where k differs from it.
    std::size_t bucketOf(std::uint64_t k) const
    {
        return k == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(k ^ last_));
    }

    std::array<std::vector<std::uint64_t>, 65> buckets_;
    std::size_t top_ = 0; // no bucket above it holds anything
    std::size_t size_ = 0;
    std::uint64_t last_ = 0;
};

} // namespace evmc::core::planner_detail
