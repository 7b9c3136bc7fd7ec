// Repeated measurements at the same abscissa (gap or current), reduced to their mean and spread:
// what the force plots of the command line and the Forces dock draw as a band.
#pragma once

#include <span>
#include <vector>

namespace evmc::physics {

struct MeasurementGroups {
    std::vector<double> x;    // distinct abscissae, ascending
    std::vector<double> mean; // mean of the ys at each x
    std::vector<double> sd;   // sample standard deviation (0 for a single measurement)
};

// Groups ys by equal xs (exact equality: the values come from the same file column). xs and ys
// have the same length; extra ys are ignored.
MeasurementGroups groupByX(std::span<const double> xs, std::span<const double> ys);

} // namespace evmc::physics
