#include "sim_parts.h"

#include "evmc/firmware/drivers/nrf24l01.h"
#include "evmc/firmware/drivers/sx1509.h"

#include <algorithm>

namespace evmc::sim {

using namespace evmc::drivers;

std::uint8_t RadioModel::status() const
{
    return static_cast<std::uint8_t>((regs_[nrf24::kStatus][0] & 0x70) | (rx_.empty() ? 0x0E : 0x00));
}

void RadioModel::select(bool on)
{
    if (on) {
        selected_ = true;
        index_ = 0;
        staged_.clear();
        return;
    }
    if (!selected_) return;
    selected_ = false;
    if (cmd_ == nrf24::kCmdWTxPayload) tx_ = staged_;
    if (cmd_ == nrf24::kCmdFlushTx) tx_.clear();
    if (cmd_ == nrf24::kCmdFlushRx) rx_.clear();
    if (cmd_ == nrf24::kCmdRRxPayload && !rx_.empty()) rx_.pop_front();
    if ((cmd_ & 0xE0) == nrf24::kCmdWRegister) {
        const std::uint8_t reg = cmd_ & 0x1F;
        if (reg == nrf24::kStatus && !staged_.empty()) regs_[reg][0] = static_cast<std::uint8_t>(regs_[reg][0] & ~(staged_[0] & 0x70));
        else
            for (std::size_t i = 0; i < staged_.size() && i < 5; ++i) regs_[reg][i] = staged_[i];
    }
}

std::uint8_t RadioModel::transfer(std::uint8_t b)
{
    if (!selected_) return 0xFF;
    if (index_++ == 0) {
        cmd_ = b;
        return status();
    }
    const int k = index_ - 2;
    if ((cmd_ & 0xE0) == nrf24::kCmdRRegister) {
        const std::uint8_t reg = cmd_ & 0x1F;
        if (reg == nrf24::kStatus) return status();
        if (reg == nrf24::kFifoStatus) return static_cast<std::uint8_t>((rx_.empty() ? 0x01 : 0x00) | (tx_.empty() ? 0x10 : 0x00));
        return regs_[reg][std::min(k, 4)];
    }
    if (cmd_ == nrf24::kCmdRRxPayload) return rx_.empty() || k >= static_cast<int>(rx_.front().size()) ? 0 : rx_.front()[static_cast<std::size_t>(k)];
    staged_.push_back(b);
    return 0;
}

void RadioModel::setCe(bool high)
{
    const bool rising = high && !ce_;
    ce_ = high;
    const std::uint8_t config = regs_[nrf24::kConfig][0];
    if (rising && (config & nrf24::kPwrUp) && !(config & nrf24::kPrimRx) && !tx_.empty()) {
        if (on_transmit) on_transmit(tx_);
        tx_.clear();
        regs_[nrf24::kStatus][0] |= nrf24::kTxDs;
    }
}

void RadioModel::receive(const std::vector<std::uint8_t>& p)
{
    const std::uint8_t config = regs_[nrf24::kConfig][0];
    if (!(config & nrf24::kPwrUp) || !(config & nrf24::kPrimRx) || !ce_) return;
    if (regs_[nrf24::kRxPwP0][0] != p.size()) return;
    if (rx_.size() < 3) rx_.push_back(p);  // the chip's RX FIFO holds three payloads
    regs_[nrf24::kStatus][0] |= nrf24::kRxDr;
}

Sx1509Model::Sx1509Model(std::uint8_t address) : address_(address) { reset(); }

void Sx1509Model::reset()
{
    std::fill(std::begin(r_), std::end(r_), 0);
    r_[sx1509::kDirB] = r_[sx1509::kDirA] = 0xFF;
    r_[sx1509::kDataB] = r_[sx1509::kDataA] = 0xFF;
    for (std::uint8_t p = 0; p < 16; ++p) r_[sx1509::intensityRegister(p)] = 0xFF;
}

void Sx1509Model::write(std::uint8_t reg, std::uint8_t value)
{
    if (reg >= 128) return;
    if (reg == sx1509::kReset) {
        if (value == 0x12) key_ = 0x12;
        else if (value == 0x34 && key_ == 0x12) reset();
        return;
    }
    r_[reg] = value;
}

int Sx1509Model::output(std::uint8_t pin) const
{
    auto bit = [&](std::uint8_t reg_b) { return ((static_cast<unsigned>(r_[reg_b]) << 8 | r_[reg_b + 1]) >> pin) & 1u; };
    if (bit(sx1509::kDirB)) return -1;
    const bool data = bit(sx1509::kDataB);
    const bool led = bit(sx1509::kLedDriverEnableB) && (r_[sx1509::kClock] & 0x60) == 0x40;
    if (led && !data) return 255 - r_[sx1509::intensityRegister(pin)];
    return data ? 255 : 0;
}

} // namespace evmc::sim
