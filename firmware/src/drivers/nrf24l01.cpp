#include "evmc/firmware/drivers/nrf24l01.h"

namespace evmc {
namespace drivers {

using namespace nrf24;

Nrf24l01::Nrf24l01(hal::SpiBus& spi, hal::OutputPin& ce, hal::Delay& delay)
    : spi_(spi), ce_(ce), delay_(delay), width_(1)
{}

uint8_t Nrf24l01::readRegister(uint8_t reg)
{
    spi_.select(true);
    spi_.transfer(static_cast<uint8_t>(kCmdRRegister | (reg & 0x1F)));
    const uint8_t v = spi_.transfer(kCmdNop);
    spi_.select(false);
    return v;
}

void Nrf24l01::writeRegister(uint8_t reg, uint8_t value) { writeRegister(reg, &value, 1); }

void Nrf24l01::writeRegister(uint8_t reg, const uint8_t* data, uint8_t len)
{
    spi_.select(true);
    spi_.transfer(static_cast<uint8_t>(kCmdWRegister | (reg & 0x1F)));
    for (uint8_t i = 0; i < len; ++i) spi_.transfer(data[i]);
    spi_.select(false);
}

uint8_t Nrf24l01::command(uint8_t cmd)
{
    spi_.select(true);
    const uint8_t status = spi_.transfer(cmd);
    spi_.select(false);
    return status;
}

bool Nrf24l01::begin(uint8_t channel, const uint8_t address[kAddressBytes], uint8_t payload_width)
{
    if (payload_width < 1 || payload_width > kMaxPayload || channel > 125) return false;
    width_ = payload_width;
    ce_.write(false);
    delay_.microseconds(5000); // power-on reset takes up to 100 ms; callers wait before begin()
    writeRegister(kConfig, static_cast<uint8_t>(kEnCrc | kCrco)); // powered down, 2-byte CRC
    writeRegister(kEnAa, 0x00);                                   // no auto-acknowledge: broadcast to many receivers
    writeRegister(kSetupRetr, 0x00);                              // no retransmission (it needs acks)
    writeRegister(kEnRxAddr, 0x01);                               // pipe 0 only
    writeRegister(kSetupAw, 0x03);                                // 5-byte addresses
    writeRegister(kRfCh, channel);
    writeRegister(kRfSetup, 0x06); // 1 Mbps, 0 dBm
    writeRegister(kRxAddrP0, address, kAddressBytes);
    writeRegister(kTxAddr, address, kAddressBytes);
    writeRegister(kRxPwP0, payload_width);
    writeRegister(kDynPd, 0x00);
    writeRegister(kFeature, 0x00);
    writeRegister(kStatus, static_cast<uint8_t>(kRxDr | kTxDs | kMaxRt)); // write 1 to clear
    command(kCmdFlushTx);
    command(kCmdFlushRx);
    return readRegister(kRfCh) == channel && readRegister(kRxPwP0) == payload_width && readRegister(kEnAa) == 0x00;
}

void Nrf24l01::startTransmitter()
{
    ce_.write(false);
    writeRegister(kConfig, static_cast<uint8_t>(kEnCrc | kCrco | kPwrUp));
    delay_.microseconds(1500); // Tpd2stby: power down -> standby-I
}

void Nrf24l01::startReceiver()
{
    writeRegister(kConfig, static_cast<uint8_t>(kEnCrc | kCrco | kPwrUp | kPrimRx));
    delay_.microseconds(1500);
    ce_.write(true);
    delay_.microseconds(130); // Tstby2a: RX settling
}

bool Nrf24l01::send(const uint8_t* payload)
{
    command(kCmdFlushTx); // a payload left over from a failed send must not go out late
    spi_.select(true);
    spi_.transfer(kCmdWTxPayload);
    for (uint8_t i = 0; i < width_; ++i) spi_.transfer(payload[i]);
    spi_.select(false);
    ce_.write(true);
    delay_.microseconds(15); // a CE pulse of at least 10 us starts the transmission
    ce_.write(false);
    for (uint8_t tries = 0; tries < 20; ++tries) {
        const uint8_t status = command(kCmdNop);
        // Bit 7 of STATUS always reads 0: 0xFF is a chip that is gone (MISO floating high), not
        // a confirmed send.
        if (status != 0xFF && (status & kTxDs)) {
            writeRegister(kStatus, kTxDs);
            return true;
        }
        delay_.microseconds(100);
    }
    return false;
}

bool Nrf24l01::receive(uint8_t* out)
{
    if (readRegister(kFifoStatus) & kRxEmpty) return false;
    spi_.select(true);
    spi_.transfer(kCmdRRxPayload);
    for (uint8_t i = 0; i < width_; ++i) out[i] = spi_.transfer(kCmdNop);
    spi_.select(false);
    writeRegister(kStatus, kRxDr);
    return true;
}

} // namespace drivers
} // namespace evmc
