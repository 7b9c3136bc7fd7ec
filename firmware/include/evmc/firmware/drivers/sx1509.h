// Semtech SX1509 16-channel I2C GPIO expander with LED driver, written from its datasheet
// (register map: RegInputDisableB 0x00 .. RegDataA 0x11, RegClock 0x1E, RegMisc 0x1F,
// RegLEDDriverEnableB/A 0x20/0x21, RegIOn0..15, RegReset 0x7D). Bank B holds pins 15..8 at the
// even address, bank A pins 7..0 at the odd one.
//
// The cube uses every pin as a push-pull output driving a TB6612FNG input, and the LED driver as
// the PWM source. In LED-driver mode a pin whose RegData bit is 0 is *low* for IOn/256 of each
// period (the LED sinks to the pin), so a high fraction `duty`/255 needs IOn = 255 - duty. Solid
// levels switch the pin's LED driver off so that an "off" input never glitches high.
#ifndef EVMC_FIRMWARE_DRIVERS_SX1509_H
#define EVMC_FIRMWARE_DRIVERS_SX1509_H

#include "evmc/firmware/drivers/hal.h"

namespace evmc {
namespace drivers {

namespace sx1509 {
const uint8_t kInputDisableB = 0x00, kInputDisableA = 0x01, kPullUpB = 0x06, kPullUpA = 0x07, kOpenDrainB = 0x0A,
              kOpenDrainA = 0x0B, kDirB = 0x0E, kDirA = 0x0F, kDataB = 0x10, kDataA = 0x11, kClock = 0x1E, kMisc = 0x1F,
              kLedDriverEnableB = 0x20, kLedDriverEnableA = 0x21, kReset = 0x7D;
const uint8_t kPinCount = 16;
// RegIOn address of pin 0..15 (pins 4-7 and 12-15 also have fade registers, hence the steps of 5).
uint8_t intensityRegister(uint8_t pin);
} // namespace sx1509

class Sx1509 {
public:
    Sx1509(hal::I2cBus& bus, uint8_t address);

    // Software reset, every pin a push-pull output driven low, internal 2 MHz oscillator for the
    // PWM. False when the device does not answer or read back.
    bool begin();
    bool setLevel(uint8_t pin, bool high);
    // High for duty/255 of the time (0 and 255 are solid levels).
    bool setPwm(uint8_t pin, uint8_t duty);
    uint8_t address() const { return address_; }

private:
    bool writeBanked(uint8_t reg_b, uint16_t bits); // writes B (high byte) then A (low byte)

    hal::I2cBus& bus_;
    uint8_t address_;
    uint16_t data_;       // shadow of RegDataB:RegDataA
    uint16_t led_enable_; // shadow of RegLEDDriverEnableB:A
};

} // namespace drivers
} // namespace evmc

#endif
