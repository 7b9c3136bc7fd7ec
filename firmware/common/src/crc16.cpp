#include "evmc/protocol/crc16.h"

namespace evmc {
namespace protocol {

uint16_t crc16Update(uint16_t crc, const uint8_t* data, size_t len)
{
    for (size_t i = 0; i < len; ++i) {
        crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(data[i]) << 8));
        for (uint8_t bit = 0; bit < 8; ++bit)
            crc = (crc & 0x8000u) ? static_cast<uint16_t>((crc << 1) ^ 0x1021u) : static_cast<uint16_t>(crc << 1);
    }
    return crc;
}

} // namespace protocol
} // namespace evmc
