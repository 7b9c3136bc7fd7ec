#include "evmc/firmware/drivers/tb6612fng.h"

namespace evmc {
namespace drivers {

BridgeInputs tb6612Inputs(int8_t polarity, uint8_t duty)
{
    BridgeInputs b;
    b.in1_duty = 0;
    b.in2_duty = 0;
    if (polarity > 0)
        b.in1_duty = duty;
    else if (polarity < 0)
        b.in2_duty = duty;
    return b;
}

} // namespace drivers
} // namespace evmc
