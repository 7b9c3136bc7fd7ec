#include "evmc/firmware/cube/cube_controller.h"

#include "evmc/protocol/messages.h"

namespace evmc {
namespace cube {

CubeController::CubeController(MagnetDriver& magnets, uint16_t cube_id, uint16_t watchdog_ms)
    : magnets_(magnets), id_(cube_id), watchdog_ms_(watchdog_ms), last_valid_ms_(0), tripped_(false), trips_(0),
      valid_(0), invalid_(0)
{
    for (uint8_t i = 0; i < protocol::kMagnetCount; ++i) {
        polarity_[i] = 0;
        duty_[i] = 0;
    }
}

void CubeController::begin(uint32_t now_ms)
{
    allOff();
    last_valid_ms_ = now_ms;
    tripped_ = false;
}

bool CubeController::anyOn() const
{
    for (uint8_t i = 0; i < protocol::kMagnetCount; ++i)
        if (polarity_[i] != 0 && duty_[i] != 0) return true;
    return false;
}

void CubeController::allOff()
{
    magnets_.allOff();
    for (uint8_t i = 0; i < protocol::kMagnetCount; ++i) {
        polarity_[i] = 0;
        duty_[i] = 0;
    }
}

bool CubeController::onRadioPayload(const uint8_t* payload, uint8_t length, uint32_t now_ms)
{
    protocol::RadioCommand commands[protocol::kMaxRadioCommands];
    const uint8_t n = protocol::readRadioPayload(payload, length, commands);
    protocol::DecodedWord words[protocol::kMaxRadioCommands];
    bool ok = n > 0;
    // A payload with one undecodable word is dropped whole: its other words cannot be trusted.
    for (uint8_t i = 0; ok && i < n; ++i) ok = protocol::decodeWord(commands[i].word, &words[i]) == protocol::kDecodeOk;
    if (!ok) {
        ++invalid_;
        return false;
    }
    ++valid_;
    last_valid_ms_ = now_ms;
    tripped_ = false;
    for (uint8_t i = 0; i < n; ++i) {
        const protocol::DecodedWord& w = words[i];
        if (w.is_control) {
            if (w.control.opcode == protocol::kOpAllOff && (w.control.cube_id == 0 || w.control.cube_id == id_))
                allOff();
            // kOpKeepAlive: feeding the watchdog above is all it does.
        } else if (w.magnet.cube_id == id_) {
            const uint8_t m = w.magnet.magnet_id;
            const uint8_t duty = w.magnet.polarity == 0 ? 0 : commands[i].duty;
            magnets_.setMagnet(m, w.magnet.polarity, duty);
            polarity_[m - 1] = w.magnet.polarity;
            duty_[m - 1] = duty;
        }
    }
    return true;
}

void CubeController::tick(uint32_t now_ms)
{
    if (tripped_) return;
    // Signed: a payload stamped a millisecond after this tick's time must not look 49 days old.
    if (static_cast<int32_t>(now_ms - last_valid_ms_) >= static_cast<int32_t>(watchdog_ms_)) {
        allOff();
        tripped_ = true;
        ++trips_;
    }
}

} // namespace cube
} // namespace evmc
