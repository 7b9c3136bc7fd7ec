#include "fake_hardware.h"

#include "evmc/firmware/drivers/nrf24l01.h"
#include "evmc/firmware/drivers/sx1509.h"

namespace evmc::fakes {

using namespace evmc::drivers;

FakeNrf24::FakeNrf24(Air& air) : air_(air)
{
    air_.radios.push_back(this);
    regs[nrf24::kConfig][0] = 0x08;
    regs[nrf24::kEnAa][0] = 0x3F;  // power-on default: auto-ack on every pipe
    regs[nrf24::kRfCh][0] = 2;
}

uint8_t FakeNrf24::status() const
{
    uint8_t s = static_cast<uint8_t>(regs[nrf24::kStatus][0] & 0x70);
    s |= rx_fifo.empty() ? 0x0E : 0x00;  // RX_P_NO = 111 when empty, pipe 0 otherwise
    return s;
}

void FakeNrf24::select(bool active)
{
    if (active) {
        selected_ = true;
        index_ = 0;
        staged_.clear();
        return;
    }
    if (!selected_) return;
    selected_ = false;
    if (cmd_ == nrf24::kCmdWTxPayload) tx_payload = staged_;
    if (cmd_ == nrf24::kCmdFlushTx) tx_payload.clear();
    if (cmd_ == nrf24::kCmdFlushRx) rx_fifo.clear();
    if (cmd_ == nrf24::kCmdRRxPayload && !rx_fifo.empty()) rx_fifo.pop_front();
    if ((cmd_ & 0xE0) == nrf24::kCmdWRegister && cmd_ < 0x40) {
        const uint8_t reg = cmd_ & 0x1F;
        if (reg == nrf24::kStatus && !staged_.empty()) regs[reg][0] = static_cast<uint8_t>(regs[reg][0] & ~(staged_[0] & 0x70));
        else
            for (std::size_t i = 0; i < staged_.size() && i < 5; ++i) regs[reg][i] = staged_[i];
    }
}

uint8_t FakeNrf24::transfer(uint8_t out)
{
    if (!selected_) return 0xFF;
    if (index_++ == 0) {
        cmd_ = out;
        return status();
    }
    const int k = index_ - 2;
    if ((cmd_ & 0xE0) == nrf24::kCmdRRegister && cmd_ < 0x20) {
        const uint8_t reg = cmd_ & 0x1F;
        if (reg == nrf24::kStatus) return status();
        if (reg == nrf24::kFifoStatus) return static_cast<uint8_t>((rx_fifo.empty() ? 0x01 : 0x00) | (tx_payload.empty() ? 0x10 : 0x00));
        return regs[reg][k < 5 ? k : 0];
    }
    if (cmd_ == nrf24::kCmdRRxPayload) return rx_fifo.empty() || k >= static_cast<int>(rx_fifo.front().size()) ? 0 : rx_fifo.front()[k];
    staged_.push_back(out);
    return 0;
}

void FakeNrf24::write(bool high)
{
    const bool rising = high && !ce;
    ce = high;
    const uint8_t config = regs[nrf24::kConfig][0];
    if (rising && (config & nrf24::kPwrUp) && !(config & nrf24::kPrimRx) && !tx_payload.empty()) {
        deliver(tx_payload);
        tx_payload.clear();
        regs[nrf24::kStatus][0] |= nrf24::kTxDs;  // no auto-ack: TX_DS as soon as it is sent
        ++transmitted;
    }
}

void FakeNrf24::deliver(const std::vector<uint8_t>& p)
{
    for (FakeNrf24* r : air_.radios) {
        if (r == this) continue;
        const uint8_t config = r->regs[nrf24::kConfig][0];
        const bool listening = (config & nrf24::kPwrUp) && (config & nrf24::kPrimRx) && r->ce;
        if (!listening || r->regs[nrf24::kRfCh][0] != regs[nrf24::kRfCh][0]) continue;
        if (r->regs[nrf24::kRxAddrP0] != regs[nrf24::kTxAddr]) continue;
        if (r->regs[nrf24::kRxPwP0][0] != p.size()) continue;  // static width must match
        if (r->rx_fifo.size() < 3) r->rx_fifo.push_back(p);
        r->regs[nrf24::kStatus][0] |= nrf24::kRxDr;
    }
}

void FakeSx1509Bus::attach(uint8_t address)
{
    auto& r = chips[address];
    r.fill(0);
    // Power-on defaults that matter here: inputs, data high, intensities full.
    r[sx1509::kDirB] = r[sx1509::kDirA] = 0xFF;
    r[sx1509::kDataB] = r[sx1509::kDataA] = 0xFF;
    for (uint8_t p = 0; p < 16; ++p) r[sx1509::intensityRegister(p)] = 0xFF;
}

bool FakeSx1509Bus::writeRegister(uint8_t device, uint8_t reg, uint8_t value)
{
    if (fail || !chips.count(device) || reg >= 128) return false;
    ++writes;
    if (reg == sx1509::kReset) {
        if (value == 0x12) reset_key_[device] = 0x12;
        else if (value == 0x34 && reset_key_[device] == 0x12) attach(device);
        return true;
    }
    chips[device][reg] = value;
    return true;
}

bool FakeSx1509Bus::readRegister(uint8_t device, uint8_t reg, uint8_t* value)
{
    if (fail || !chips.count(device) || reg >= 128) return false;
    *value = chips.at(device)[reg];
    return true;
}

int FakeSx1509Bus::output(uint8_t device, uint8_t pin) const
{
    const auto& r = chips.at(device);
    auto bit = [&](uint8_t reg_b) {
        const uint16_t v = static_cast<uint16_t>((r[reg_b] << 8) | r[reg_b + 1]);
        return (v >> pin) & 1;
    };
    if (bit(sx1509::kDirB)) return -1;
    const bool data = bit(sx1509::kDataB);
    const bool led = bit(sx1509::kLedDriverEnableB) && (r[sx1509::kClock] & 0x60) == 0x40;
    if (led && !data) return 255 - r[sx1509::intensityRegister(pin)];  // low for IOn/255 of the time
    return data ? 255 : 0;
}

} // namespace evmc::fakes
