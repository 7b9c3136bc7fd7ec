// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR), the
// check value of every frame on the host <-> transmitter serial link. C++11, no standard library.
// Chosen over CRC-16/ARC because it detects every burst error up to 16 bits and every odd number of
// bit errors, and the bitwise form costs no table on the ATmega328P's 2 KB of RAM.
#ifndef EVMC_FIRMWARE_COMMON_CRC16_H
#define EVMC_FIRMWARE_COMMON_CRC16_H

#include <stddef.h>
#include <stdint.h>

namespace evmc {
namespace protocol {

const uint16_t kCrc16Init = 0xFFFFu;

// Continues a running CRC over `len` bytes; start with kCrc16Init.
uint16_t crc16Update(uint16_t crc, const uint8_t* data, size_t len);
inline uint16_t crc16(const uint8_t* data, size_t len) { return crc16Update(kCrc16Init, data, len); }

} // namespace protocol
} // namespace evmc

#endif
