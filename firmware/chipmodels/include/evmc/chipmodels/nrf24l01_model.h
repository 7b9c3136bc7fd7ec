// An nRF24L01 as its SPI bus and CE pin show it, modelled on Nordic's product specification:
// register file (with the power-on defaults that matter), TX payload, three-deep RX FIFO, STATUS
// flags (TX_DS set as soon as a payload goes out, as without auto-acknowledge). One model serves
// the driver tests (tests/firmware) and the simavr runner (evmc-txsim), so the chip the firmware
// is tested against is the chip it is simulated with.
#pragma once

#include "evmc/firmware/drivers/hal.h"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace evmc::chipmodels {

class Nrf24l01Model;

// Every model on one Air hears the others on the same channel and address with the same width.
struct Air {
    std::vector<Nrf24l01Model*> radios;
};

class Nrf24l01Model : public hal::SpiBus, public hal::OutputPin {
public:
    explicit Nrf24l01Model(Air* air = nullptr);
    explicit Nrf24l01Model(Air& air) : Nrf24l01Model(&air) {}
    ~Nrf24l01Model();
    Nrf24l01Model(const Nrf24l01Model&) = delete;
    Nrf24l01Model& operator=(const Nrf24l01Model&) = delete;

    void select(bool active) override; // CSN low
    std::uint8_t transfer(std::uint8_t out) override;
    void write(bool high) override; // CE: a rising edge sends the TX payload when powered up as PTX
    // A payload on the air: kept when listening (PWR_UP, PRIM_RX, CE high) with the same static width.
    void receive(const std::vector<std::uint8_t>& payload);
    bool listening() const;

    std::function<void(const std::vector<std::uint8_t>&)> on_transmit; // every payload sent
    bool absent = false; // unplugged: MISO floats high (0xFF), nothing is stored or sent

    std::array<std::array<std::uint8_t, 5>, 0x20> regs{};
    std::deque<std::vector<std::uint8_t>> rx_fifo;
    std::vector<std::uint8_t> tx_payload;
    bool ce = false;
    int transmitted = 0;

private:
    std::uint8_t status() const;

    Air* air_;
    bool selected_ = false;
    int index_ = 0;
    std::uint8_t cmd_ = 0;
    std::vector<std::uint8_t> staged_;
};

} // namespace evmc::chipmodels
