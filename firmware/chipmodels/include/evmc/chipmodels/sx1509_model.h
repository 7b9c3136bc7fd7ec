// SX1509 I/O expanders as the I2C bus shows them, modelled on Semtech's datasheet: the register
// file with its power-on defaults, the software reset key (0x12, 0x34 to RegReset), and the pin
// outputs the registers imply (inputs, push-pull levels, the LED driver's PWM). One model serves
// the driver tests and the simavr runner's cube images.
#pragma once

#include "evmc/firmware/drivers/hal.h"

#include <array>
#include <cstdint>
#include <map>

namespace evmc::chipmodels {

class Sx1509Model {
public:
    explicit Sx1509Model(std::uint8_t address);
    std::uint8_t address() const { return address_; }
    void write(std::uint8_t reg, std::uint8_t value);
    std::uint8_t read(std::uint8_t reg) const { return reg < regs.size() ? regs[reg] : 0; }
    // What the pin drives: -1 input (high impedance), else the fraction of time high in 1/255.
    int output(std::uint8_t pin) const;
    void reset(); // power-on state

    std::array<std::uint8_t, 128> regs{};

private:
    std::uint8_t address_;
    std::uint8_t key_ = 0;
};

// Several SX1509s on one I2C bus (7-bit addresses); register access as the driver does it.
class Sx1509Bus : public hal::I2cBus {
public:
    void attach(std::uint8_t address); // a chip at power-on
    Sx1509Model* find(std::uint8_t address);
    bool writeRegister(std::uint8_t device, std::uint8_t reg, std::uint8_t value) override;
    bool readRegister(std::uint8_t device, std::uint8_t reg, std::uint8_t* value) override;
    int output(std::uint8_t device, std::uint8_t pin) const { return chips_.at(device).output(pin); }

    int writes = 0;
    bool fail = false; // no chip acknowledges

private:
    std::map<std::uint8_t, Sx1509Model> chips_;
};

} // namespace evmc::chipmodels
