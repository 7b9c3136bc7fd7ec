#include "evmc/protocol/command.h"

namespace evmc {
namespace protocol {

namespace {
const uint16_t kControlBit = 0x8000u;
} // namespace

bool encodeMagnetCommand(uint16_t cube_id, uint8_t magnet_id, int8_t polarity, int16_t* out)
{
    if (cube_id < 1 || cube_id > kMaxCubeId) return false;
    if (magnet_id < 1 || magnet_id > kMagnetCount) return false;
    uint16_t code;
    if (polarity == 0)
        code = 0u;
    else if (polarity == 1)
        code = 1u;
    else if (polarity == -1)
        code = 3u;
    else
        return false;
    const uint16_t word = static_cast<uint16_t>((cube_id << 6) | (static_cast<uint16_t>(magnet_id) << 2) | code);
    *out = static_cast<int16_t>(word);
    return true;
}

bool encodeControl(uint8_t opcode, uint16_t cube_id, int16_t* out)
{
    if (opcode > kOpKeepAlive) return false;
    if (cube_id > kMaxCubeId) return false;
    const uint16_t word = static_cast<uint16_t>(kControlBit | (static_cast<uint16_t>(opcode) << 12) | cube_id);
    *out = static_cast<int16_t>(word);
    return true;
}

DecodeStatus decodeWord(int16_t value, DecodedWord* out)
{
    const uint16_t word = static_cast<uint16_t>(value);
    DecodedWord d;
    d.magnet.cube_id = 0;
    d.magnet.magnet_id = 0;
    d.magnet.polarity = 0;
    d.control.opcode = 0;
    d.control.cube_id = 0;
    if (word & kControlBit) {
        const uint8_t opcode = static_cast<uint8_t>((word >> 12) & 0x7u);
        if (opcode > kOpKeepAlive) return kDecodeBadOpcode;
        if ((word >> 9) & 0x7u) return kDecodeReservedBits;
        d.is_control = true;
        d.control.opcode = opcode;
        d.control.cube_id = static_cast<uint16_t>(word & 0x1FFu);
        if (d.control.cube_id > kMaxCubeId) return kDecodeBadCube;
    } else {
        d.is_control = false;
        const uint16_t cube = static_cast<uint16_t>((word >> 6) & 0x1FFu);
        const uint8_t magnet = static_cast<uint8_t>((word >> 2) & 0xFu);
        const uint8_t code = static_cast<uint8_t>(word & 0x3u);
        if (cube == 0) return kDecodeBadCube;
        if (magnet < 1 || magnet > kMagnetCount) return kDecodeBadMagnet;
        if (code == 2u) return kDecodeBadPolarity;
        d.magnet.cube_id = cube;
        d.magnet.magnet_id = magnet;
        d.magnet.polarity = code == 0u ? 0 : (code == 1u ? 1 : -1);
    }
    *out = d;
    return kDecodeOk;
}

} // namespace protocol
} // namespace evmc
