#include "evmc/firmware/drivers/sx1509.h"

namespace evmc {
namespace drivers {

using namespace sx1509;

uint8_t sx1509::intensityRegister(uint8_t pin)
{
    const uint8_t group = static_cast<uint8_t>(pin / 4); // 0..3
    const uint8_t k = static_cast<uint8_t>(pin % 4);
    switch (group) {
    case 0: return static_cast<uint8_t>(0x2A + 3 * k);
    case 1: return static_cast<uint8_t>(0x36 + 5 * k);
    case 2: return static_cast<uint8_t>(0x4A + 3 * k);
    default: return static_cast<uint8_t>(0x56 + 5 * k);
    }
}

Sx1509::Sx1509(hal::I2cBus& bus, uint8_t address) : bus_(bus), address_(address), data_(0), led_enable_(0) {}

bool Sx1509::writeBanked(uint8_t reg_b, uint16_t bits)
{
    return bus_.writeRegister(address_, reg_b, static_cast<uint8_t>(bits >> 8)) &&
           bus_.writeRegister(address_, static_cast<uint8_t>(reg_b + 1), static_cast<uint8_t>(bits & 0xFF));
}

bool Sx1509::begin()
{
    data_ = 0;
    led_enable_ = 0;
    // Software reset: the datasheet's two-key sequence.
    if (!bus_.writeRegister(address_, kReset, 0x12)) return false;
    if (!bus_.writeRegister(address_, kReset, 0x34)) return false;
    bool ok = writeBanked(kInputDisableB, 0xFFFF) // outputs only; the LED driver wants inputs off
              && writeBanked(kPullUpB, 0x0000) && writeBanked(kOpenDrainB, 0x0000) // push-pull
              && writeBanked(kDataB, 0x0000)                // low before the pins become outputs: bridges coast
              && writeBanked(kDirB, 0x0000)                 // 0 = output
              && bus_.writeRegister(address_, kClock, 0x40) // internal 2 MHz oscillator
              && bus_.writeRegister(address_, kMisc, 0x10)  // LED clock = fOSC / 1, linear mode
              && writeBanked(kLedDriverEnableB, 0x0000);
    if (!ok) return false;
    uint8_t dir = 0xFF;
    return bus_.readRegister(address_, kDirA, &dir) && dir == 0x00;
}

bool Sx1509::setLevel(uint8_t pin, bool high)
{
    if (pin >= kPinCount) return false;
    const uint16_t bit = static_cast<uint16_t>(1u << pin);
    bool ok = true;
    if (high) {
        data_ = static_cast<uint16_t>(data_ | bit);
        ok = writeBanked(kDataB, data_);
        if (led_enable_ & bit) {
            led_enable_ = static_cast<uint16_t>(led_enable_ & ~bit);
            ok = ok && writeBanked(kLedDriverEnableB, led_enable_);
        }
    } else {
        if (led_enable_ & bit) {
            led_enable_ = static_cast<uint16_t>(led_enable_ & ~bit);
            ok = writeBanked(kLedDriverEnableB, led_enable_);
        }
        data_ = static_cast<uint16_t>(data_ & ~bit);
        ok = ok && writeBanked(kDataB, data_);
    }
    return ok;
}

bool Sx1509::setPwm(uint8_t pin, uint8_t duty)
{
    if (pin >= kPinCount) return false;
    if (duty == 0) return setLevel(pin, false);
    if (duty == 255) return setLevel(pin, true);
    const uint16_t bit = static_cast<uint16_t>(1u << pin);
    bool ok = bus_.writeRegister(address_, intensityRegister(pin), static_cast<uint8_t>(255 - duty));
    if (!(led_enable_ & bit)) {
        led_enable_ = static_cast<uint16_t>(led_enable_ | bit);
        ok = ok && writeBanked(kLedDriverEnableB, led_enable_);
    }
    if (data_ & bit) {
        data_ = static_cast<uint16_t>(data_ & ~bit);
        ok = ok && writeBanked(kDataB, data_);
    }
    return ok;
}

} // namespace drivers
} // namespace evmc
