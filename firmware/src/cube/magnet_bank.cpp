#include "evmc/firmware/cube/magnet_bank.h"

#include "evmc/protocol/command.h"
#include "evmc/firmware/drivers/tb6612fng.h"

namespace evmc {
namespace cube {

MagnetBank::MagnetBank(drivers::Sx1509& first, drivers::Sx1509& second)
    : first_(first), second_(second), failures_(0), ready_(false)
{}

bool MagnetBank::begin()
{
    failures_ = 0;
    ready_ = first_.begin() && second_.begin();
    if (!ready_) return false;
    // begin() leaves every pin low: all IN low (coast) and STBY low. Leave standby now.
    for (uint8_t b = 0; b < 3; ++b) {
        check(first_.setLevel(static_cast<uint8_t>(12 + b), true));
        check(second_.setLevel(static_cast<uint8_t>(12 + b), true));
    }
    return failures_ == 0;
}

void MagnetBank::setMagnet(uint8_t magnet_id, int8_t polarity, uint8_t duty)
{
    if (!ready_ || magnet_id < 1 || magnet_id > protocol::kMagnetCount) return;
    const uint8_t index = static_cast<uint8_t>(magnet_id - 1);
    drivers::Sx1509& x = expander(index);
    const uint8_t k = static_cast<uint8_t>(index % 6);
    const drivers::BridgeInputs in = drivers::tb6612Inputs(polarity, duty);
    // Lower the input that goes off first, so both are never high at once (short brake).
    if (in.in1_duty == 0) {
        check(x.setPwm(static_cast<uint8_t>(2 * k), 0));
        check(x.setPwm(static_cast<uint8_t>(2 * k + 1), in.in2_duty));
    } else {
        check(x.setPwm(static_cast<uint8_t>(2 * k + 1), 0));
        check(x.setPwm(static_cast<uint8_t>(2 * k), in.in1_duty));
    }
}

void MagnetBank::allOff()
{
    // Standby first: one write per bridge stops the current even if a later write fails.
    for (uint8_t b = 0; b < 3; ++b) {
        first_.setLevel(static_cast<uint8_t>(12 + b), false);
        second_.setLevel(static_cast<uint8_t>(12 + b), false);
    }
    for (uint8_t pin = 0; pin < 12; ++pin) {
        check(first_.setLevel(pin, false));
        check(second_.setLevel(pin, false));
    }
    if (!ready_) return;
    for (uint8_t b = 0; b < 3; ++b) {
        check(first_.setLevel(static_cast<uint8_t>(12 + b), true));
        check(second_.setLevel(static_cast<uint8_t>(12 + b), true));
    }
}

} // namespace cube
} // namespace evmc
