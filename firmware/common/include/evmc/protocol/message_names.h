// The names of the link's message types and transmitter states, as docs/protocol.md spells them:
// one table for the host's log, the emulator's and the simavr runner's event files. Host builds
// only (the AVR images never print them, so their strings stay out of its 2 KB of RAM).
#ifndef EVMC_FIRMWARE_COMMON_MESSAGE_NAMES_H
#define EVMC_FIRMWARE_COMMON_MESSAGE_NAMES_H

#include <stdint.h>

namespace evmc {
namespace protocol {

// "PING", "STATUS", ... "STATUS_REPORT"; "?" for a type the protocol does not define.
const char* messageTypeName(uint8_t type);
// "idle", "armed", "running"; "?" otherwise.
const char* stateName(uint8_t state);

} // namespace protocol
} // namespace evmc

#endif
