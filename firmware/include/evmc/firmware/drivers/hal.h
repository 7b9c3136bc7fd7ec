// The thin hardware interface under the drivers: what the firmware needs from the board, no more.
// The AVR images implement it over the Arduino core (firmware/avr/arduino_hal.h); the host tests
// and the emulator implement it with fakes. C++11, no standard library.
#ifndef EVMC_FIRMWARE_DRIVERS_HAL_H
#define EVMC_FIRMWARE_DRIVERS_HAL_H

#include <stdint.h>

namespace evmc {
namespace hal {

// SPI master, mode 0, MSB first. select(true) pulls the device's chip select low.
class SpiBus {
public:
    virtual void select(bool active) = 0;
    virtual uint8_t transfer(uint8_t out) = 0;

protected:
    ~SpiBus() {}
};

// I2C master with register access (7-bit device address). Return false when the device does not
// acknowledge.
class I2cBus {
public:
    virtual bool writeRegister(uint8_t device, uint8_t reg, uint8_t value) = 0;
    virtual bool readRegister(uint8_t device, uint8_t reg, uint8_t* value) = 0;

protected:
    ~I2cBus() {}
};

class OutputPin {
public:
    virtual void write(bool high) = 0;

protected:
    ~OutputPin() {}
};

class Delay {
public:
    virtual void microseconds(uint16_t us) = 0;

protected:
    ~Delay() {}
};

} // namespace hal
} // namespace evmc

#endif
