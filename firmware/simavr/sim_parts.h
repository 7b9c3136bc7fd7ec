// Peripheral models for evmc-txsim, at the level the firmware's drivers talk to them: an
// nRF24L01 on SPI (registers, TX payload, RX FIFO, CE) and an SX1509 on I2C (registers, the
// reset key, the pin outputs they imply).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace evmc::sim {

class RadioModel {
public:
    void select(bool on);
    std::uint8_t transfer(std::uint8_t b);
    void setCe(bool high);
    // A payload on the air: kept when listening (PWR_UP, PRIM_RX, CE high, same width).
    void receive(const std::vector<std::uint8_t>& payload);
    std::function<void(const std::vector<std::uint8_t>&)> on_transmit;

private:
    std::uint8_t status() const;

    std::uint8_t regs_[32][5] = {};
    bool selected_ = false;
    int index_ = 0;
    std::uint8_t cmd_ = 0;
    std::vector<std::uint8_t> staged_, tx_;
    std::deque<std::vector<std::uint8_t>> rx_;
    bool ce_ = false;
};

class Sx1509Model {
public:
    explicit Sx1509Model(std::uint8_t address);
    std::uint8_t address() const { return address_; }
    void write(std::uint8_t reg, std::uint8_t value);
    std::uint8_t read(std::uint8_t reg) const { return reg < 128 ? r_[reg] : 0; }
    // -1 input; else the fraction of time high, in 1/255.
    int output(std::uint8_t pin) const;

private:
    void reset();
    std::uint8_t address_;
    std::uint8_t r_[128] = {};
    std::uint8_t key_ = 0;
};

} // namespace evmc::sim
