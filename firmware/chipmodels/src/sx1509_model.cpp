#include "evmc/chipmodels/sx1509_model.h"

#include "evmc/firmware/drivers/sx1509.h"

namespace evmc::chipmodels {

using namespace evmc::drivers;

Sx1509Model::Sx1509Model(std::uint8_t address) : address_(address) { reset(); }

void Sx1509Model::reset()
{
    regs.fill(0);
    // Power-on defaults that matter here: inputs, data high, intensities full.
    regs[sx1509::kDirB] = regs[sx1509::kDirA] = 0xFF;
    regs[sx1509::kDataB] = regs[sx1509::kDataA] = 0xFF;
    for (std::uint8_t p = 0; p < 16; ++p) regs[sx1509::intensityRegister(p)] = 0xFF;
    key_ = 0;
}

void Sx1509Model::write(std::uint8_t reg, std::uint8_t value)
{
    if (reg >= regs.size()) return;
    if (reg == sx1509::kReset) {
        if (value == 0x12)
            key_ = 0x12;
        else if (value == 0x34 && key_ == 0x12)
            reset();
        return;
    }
    regs[reg] = value;
}

int Sx1509Model::output(std::uint8_t pin) const
{
    auto bit = [&](std::uint8_t reg_b) {
        return ((static_cast<unsigned>(regs[reg_b]) << 8 | regs[reg_b + 1u]) >> pin) & 1u;
    };
    if (bit(sx1509::kDirB)) return -1;
    const bool data = bit(sx1509::kDataB);
    const bool led = bit(sx1509::kLedDriverEnableB) && (regs[sx1509::kClock] & 0x60) == 0x40;
    if (led && !data) return 255 - regs[sx1509::intensityRegister(pin)]; // low for IOn/255 of the time
    return data ? 255 : 0;
}

void Sx1509Bus::attach(std::uint8_t address) { chips_.insert_or_assign(address, Sx1509Model(address)); }

Sx1509Model* Sx1509Bus::find(std::uint8_t address)
{
    const auto it = chips_.find(address);
    return it == chips_.end() ? nullptr : &it->second;
}

bool Sx1509Bus::writeRegister(std::uint8_t device, std::uint8_t reg, std::uint8_t value)
{
    Sx1509Model* chip = find(device);
    if (fail || !chip || reg >= chip->regs.size()) return false;
    ++writes;
    chip->write(reg, value);
    return true;
}

bool Sx1509Bus::readRegister(std::uint8_t device, std::uint8_t reg, std::uint8_t* value)
{
    Sx1509Model* chip = find(device);
    if (fail || !chip || reg >= chip->regs.size()) return false;
    *value = chip->read(reg);
    return true;
}

} // namespace evmc::chipmodels
