// The hardware under the drivers in these tests: the datasheet-modelled chips of
// firmware/chipmodels (the same ones evmc-txsim simulates with), so that the drivers are tested
// against what the chips do rather than against a list of expected writes.
#pragma once

#include "evmc/chipmodels/nrf24l01_model.h"
#include "evmc/chipmodels/sx1509_model.h"
#include "evmc/firmware/drivers/hal.h"

namespace evmc::fakes {

using Air = chipmodels::Air;
using FakeNrf24 = chipmodels::Nrf24l01Model;
using FakeSx1509Bus = chipmodels::Sx1509Bus;

struct NoDelay : hal::Delay {
    void microseconds(uint16_t us) override { total_us += us; }
    long total_us = 0;
};

} // namespace evmc::fakes
