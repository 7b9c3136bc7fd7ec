// The cube's logic: radio payloads in, magnet settings out, and the watchdog. C++11, no standard
// library; the AVR image and the emulator run exactly this.
//
// A cube keeps the magnet commands addressed to its ID and the control words addressed to its ID
// or broadcast (ID 0). Any valid radio payload, whoever it addresses, feeds the watchdog: it proves
// the link is alive (the transmitter sends a keep-alive in every idle message slot). When no valid
// payload came for watchdog_ms, every magnet goes off: a magnet drawing 1.2 A must never stay on
// because the link died.
#ifndef EVMC_FIRMWARE_CUBE_CUBE_CONTROLLER_H
#define EVMC_FIRMWARE_CUBE_CUBE_CONTROLLER_H

#include "evmc/protocol/command.h"
#include "evmc/firmware/cube/magnet_driver.h"

#include <stdint.h>

namespace evmc {
namespace cube {

// 10 message slots of 20 ms: a few lost packets do not drop a maneuver, a dead link stops within
// a fifth of a second.
const uint16_t kDefaultWatchdogMs = 200;

class CubeController {
public:
    CubeController(MagnetDriver& magnets, uint16_t cube_id, uint16_t watchdog_ms = kDefaultWatchdogMs);

    void begin(uint32_t now_ms); // every magnet off, watchdog started
    // Returns true when the payload was valid (and fed the watchdog).
    bool onRadioPayload(const uint8_t* payload, uint8_t length, uint32_t now_ms);
    void tick(uint32_t now_ms); // call often: the watchdog

    uint16_t id() const { return id_; }
    void setId(uint16_t id) { id_ = id; }
    bool watchdogTripped() const { return tripped_; }
    uint16_t watchdogTrips() const { return trips_; }
    uint16_t validPayloads() const { return valid_; }
    uint16_t invalidPayloads() const { return invalid_; }
    // The commanded state (what the driver was last told), for status and tests.
    int8_t polarity(uint8_t magnet_id) const
    {
        return magnet_id >= 1 && magnet_id <= protocol::kMagnetCount ? polarity_[magnet_id - 1] : 0;
    }
    uint8_t duty(uint8_t magnet_id) const
    {
        return magnet_id >= 1 && magnet_id <= protocol::kMagnetCount ? duty_[magnet_id - 1] : 0;
    }
    bool anyOn() const;

private:
    void allOff();

    MagnetDriver& magnets_;
    uint16_t id_;
    uint16_t watchdog_ms_;
    uint32_t last_valid_ms_;
    bool tripped_;
    uint16_t trips_;
    uint16_t valid_;
    uint16_t invalid_;
    int8_t polarity_[protocol::kMagnetCount];
    uint8_t duty_[protocol::kMagnetCount];
};

} // namespace cube
} // namespace evmc

#endif
