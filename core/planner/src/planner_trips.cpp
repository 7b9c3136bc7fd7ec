#include "planner_trips.h"

#include <algorithm>

namespace evmc::core::planner_detail {

std::vector<Step> TripSearch::path(int slot, int cell) const
{
    std::vector<Step> out;
    for (int c = cell; c != home_; c = parent_[static_cast<std::size_t>(c)])
        out.push_back({slot, parent_[static_cast<std::size_t>(c)], c, via_[static_cast<std::size_t>(c)],
                       trav_[static_cast<std::size_t>(c)] != 0});
    std::reverse(out.begin(), out.end());
    return out;
}

} // namespace evmc::core::planner_detail
