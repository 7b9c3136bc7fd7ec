// Toshiba TB6612FNG dual H-bridge, one channel per electromagnet. Truth table (datasheet; facts.md
// section 6): IN1 H, IN2 L, PWM H -> forward (CW); IN1 L, IN2 H -> reverse (CCW); PWM L or
// IN1 = IN2 = H -> short brake; IN1 = IN2 = L -> stop (coast); STBY L -> every output off.
//
// The cube has 32 expander pins for 12 channels, not the 36 lines of IN1/IN2/PWM each, so PWM is
// tied high and the duty is applied to the active IN pin: the bridge alternates between drive and
// coast (decaying through the body diodes), never short brake, so the two inputs are never high
// together.
#ifndef EVMC_FIRMWARE_DRIVERS_TB6612FNG_H
#define EVMC_FIRMWARE_DRIVERS_TB6612FNG_H

#include <stdint.h>

namespace evmc {
namespace drivers {

struct BridgeInputs {
    uint8_t in1_duty; // 0 = solid low, 255 = solid high
    uint8_t in2_duty;
};

// Polarity +1 drives forward (IN1), -1 reverse (IN2), 0 coasts; a duty of 0 also coasts.
BridgeInputs tb6612Inputs(int8_t polarity, uint8_t duty);

} // namespace drivers
} // namespace evmc

#endif
