#include "evmc/physics/measurement_groups.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace evmc::physics {

MeasurementGroups groupByX(std::span<const double> xs, std::span<const double> ys)
{
    std::map<double, std::vector<double>> groups;
    const std::size_t n = std::min(xs.size(), ys.size());
    for (std::size_t i = 0; i < n; ++i) groups[xs[i]].push_back(ys[i]);
    MeasurementGroups g;
    for (const auto& [x, v] : groups) {
        double mean = 0;
        for (double y : v) mean += y;
        mean /= double(v.size());
        double ss = 0;
        for (double y : v) ss += (y - mean) * (y - mean);
        g.x.push_back(x);
        g.mean.push_back(mean);
        g.sd.push_back(v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0.0);
    }
    return g;
}

} // namespace evmc::physics
