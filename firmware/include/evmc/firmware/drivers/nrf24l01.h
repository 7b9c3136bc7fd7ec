// nRF24L01(+) radio over SPI, written from Nordic's product specification (v2.0 / v1.0+):
// registers CONFIG 0x00 .. FEATURE 0x1D, commands R_REGISTER 000AAAAA, W_REGISTER 001AAAAA,
// R_RX_PAYLOAD 0x61, W_TX_PAYLOAD 0xA0, FLUSH_TX 0xE1, FLUSH_RX 0xE2, NOP 0xFF.
//
// Configured for one-to-many broadcast: auto-acknowledge and retransmission off (acks from many
// receivers would collide, facts.md section 6), static payload width, 2-byte CRC, 1 Mbps, pipe 0.
#ifndef EVMC_FIRMWARE_DRIVERS_NRF24L01_H
#define EVMC_FIRMWARE_DRIVERS_NRF24L01_H

#include "evmc/firmware/drivers/hal.h"

namespace evmc {
namespace drivers {

namespace nrf24 {
const uint8_t kConfig = 0x00, kEnAa = 0x01, kEnRxAddr = 0x02, kSetupAw = 0x03, kSetupRetr = 0x04, kRfCh = 0x05,
              kRfSetup = 0x06, kStatus = 0x07, kRxAddrP0 = 0x0A, kTxAddr = 0x10, kRxPwP0 = 0x11, kFifoStatus = 0x17,
              kDynPd = 0x1C, kFeature = 0x1D;
const uint8_t kCmdRRegister = 0x00, kCmdWRegister = 0x20, kCmdRRxPayload = 0x61, kCmdWTxPayload = 0xA0,
              kCmdFlushTx = 0xE1, kCmdFlushRx = 0xE2, kCmdNop = 0xFF;
// CONFIG bits
const uint8_t kPrimRx = 0x01, kPwrUp = 0x02, kCrco = 0x04, kEnCrc = 0x08;
// STATUS bits
const uint8_t kMaxRt = 0x10, kTxDs = 0x20, kRxDr = 0x40;
// FIFO_STATUS bits
const uint8_t kRxEmpty = 0x01;
const uint8_t kAddressBytes = 5;
const uint8_t kMaxPayload = 32;
} // namespace nrf24

class Nrf24l01 {
public:
    Nrf24l01(hal::SpiBus& spi, hal::OutputPin& ce, hal::Delay& delay);

    // Writes the whole configuration (powered down). False when the chip does not read back what
    // was written (absent or miswired), so the firmware can report it instead of sending nothing.
    bool begin(uint8_t channel, const uint8_t address[nrf24::kAddressBytes], uint8_t payload_width);
    void startTransmitter();
    void startReceiver();
    // Sends one payload of payload_width bytes; false when TX_DS did not come within ~2 ms (or the
    // chip does not answer on SPI at all).
    bool send(const uint8_t* payload);
    // True and the payload in `out` (payload_width bytes) when one was received.
    bool receive(uint8_t* out);

    uint8_t readRegister(uint8_t reg);
    void writeRegister(uint8_t reg, uint8_t value);

private:
    void writeRegister(uint8_t reg, const uint8_t* data, uint8_t len);
    uint8_t command(uint8_t cmd);

    hal::SpiBus& spi_;
    hal::OutputPin& ce_;
    hal::Delay& delay_;
    uint8_t width_;
};

} // namespace drivers
} // namespace evmc

#endif
