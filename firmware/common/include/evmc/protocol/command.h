// The 16-bit command word of the ElectroVoxel radio link, shared by the app and the AVR firmware.
// C++11 without the standard library: avr-gcc builds this file too.
//
// Bit layout (the word is sent as a signed 16-bit integer, little endian, as in the paper):
//
//   Magnet command (bit 15 = 0, so the signed value is >= 0):
//     15 | 14 ........ 6 | 5 ... 2 | 1 0
//      0 |  cube ID 1-511 | magnet  | polarity code: 00 off, 01 +1, 11 -1 (10 is invalid)
//                         |  1..12  |
//   Control word (bit 15 = 1, so the signed value is < 0):
//     15 | 14 13 12 | 11 ... 9 | 8 ......... 0
//      1 |  opcode  | reserved |  cube ID (0 = every cube)
//     opcodes: 0 ALL_OFF (every magnet of the addressed cubes off), 1 KEEPALIVE (feeds the cube
//     watchdog, changes nothing).
//
// PWM duty (0..255) travels beside the word in the radio payload (see docs/protocol.md); a command
// without one drives at full duty (255).
// The largest addressable cube ID is 511 (kMaxCubeId). Cube ID 0 is never a cube: in a control word
// it means "broadcast".
#ifndef EVMC_FIRMWARE_COMMON_COMMAND_H
#define EVMC_FIRMWARE_COMMON_COMMAND_H

#include <stdint.h>

namespace evmc {
namespace protocol {

const uint16_t kMaxCubeId = 511;
const uint8_t kMagnetCount = 12;
const uint8_t kFullDuty = 255;

enum ControlOpcode { kOpAllOff = 0, kOpKeepAlive = 1 };

enum DecodeStatus {
    kDecodeOk = 0,
    kDecodeBadCube = 1,     // magnet command with cube ID 0
    kDecodeBadMagnet = 2,   // magnet ID 0 or 13..15
    kDecodeBadPolarity = 3, // polarity code 10
    kDecodeBadOpcode = 4,   // control opcode not defined
    kDecodeReservedBits = 5 // reserved bits of a control word set
};

struct MagnetCommand {
    uint16_t cube_id;  // 1..511
    uint8_t magnet_id; // 1..12
    int8_t polarity;   // -1, 0, +1
};

struct ControlCommand {
    uint8_t opcode;   // ControlOpcode
    uint16_t cube_id; // 0 = every cube
};

struct DecodedWord {
    bool is_control;
    MagnetCommand magnet;   // valid when !is_control
    ControlCommand control; // valid when is_control
};

// Returns false (and leaves *out alone) when an argument is out of range.
bool encodeMagnetCommand(uint16_t cube_id, uint8_t magnet_id, int8_t polarity, int16_t* out);
bool encodeControl(uint8_t opcode, uint16_t cube_id, int16_t* out);

DecodeStatus decodeWord(int16_t word, DecodedWord* out);

} // namespace protocol
} // namespace evmc

#endif
