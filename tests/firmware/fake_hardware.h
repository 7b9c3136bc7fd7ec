// Fakes of the cube's and transmitter's hardware, modelled on the datasheets' behaviour, so that
// the drivers are tested against what the chips do rather than against a list of expected writes.
#pragma once

#include "evmc/firmware/drivers/hal.h"

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <vector>

namespace evmc::fakes {

class FakeNrf24;

// Every FakeNrf24 in one Air hears the others (same channel, address and payload width).
struct Air {
    std::vector<FakeNrf24*> radios;
};

// An nRF24L01 as seen through SPI and CE: register file, TX and RX FIFOs, STATUS flags.
class FakeNrf24 : public hal::SpiBus, public hal::OutputPin {
public:
    explicit FakeNrf24(Air& air);
    void select(bool active) override;
    uint8_t transfer(uint8_t out) override;
    void write(bool high) override;  // CE

    std::array<std::array<uint8_t, 5>, 0x20> regs{};
    std::deque<std::vector<uint8_t>> rx_fifo;
    std::vector<uint8_t> tx_payload;
    bool ce = false;
    int transmitted = 0;

private:
    uint8_t status() const;
    void deliver(const std::vector<uint8_t>& p);

    Air& air_;
    bool selected_ = false;
    int index_ = 0;
    uint8_t cmd_ = 0;
    std::vector<uint8_t> staged_;
};

struct NoDelay : hal::Delay {
    void microseconds(uint16_t us) override { total_us += us; }
    long total_us = 0;
};

// SX1509s on one I2C bus: registers, the reset key sequence, and the pin outputs they imply.
class FakeSx1509Bus : public hal::I2cBus {
public:
    void attach(uint8_t address);
    bool writeRegister(uint8_t device, uint8_t reg, uint8_t value) override;
    bool readRegister(uint8_t device, uint8_t reg, uint8_t* value) override;
    // What the pin drives: -1 input (high impedance), else the fraction of time high in 1/255.
    int output(uint8_t device, uint8_t pin) const;
    std::map<uint8_t, std::array<uint8_t, 128>> chips;
    int writes = 0;
    bool fail = false;

private:
    std::map<uint8_t, uint8_t> reset_key_;
};

} // namespace evmc::fakes
