// Consistent Overhead Byte Stuffing (Cheshire & Baker 1999): removes every zero byte from a block so
// that 0x00 can delimit frames on the serial line. The overhead is one byte per 254 bytes (plus one),
// and a receiver resynchronises at the next 0x00 after any corruption. C++11, no standard library.
#ifndef EVMC_FIRMWARE_COMMON_COBS_H
#define EVMC_FIRMWARE_COMMON_COBS_H

#include <stddef.h>
#include <stdint.h>

namespace evmc {
namespace protocol {

// The largest encoding of `len` bytes (without the 0x00 delimiter).
inline size_t cobsMaxEncodedSize(size_t len) { return len + len / 254 + 1; }

// Encodes `len` bytes into `out` (capacity `out_cap`). Returns the encoded length, or 0 when it does
// not fit. The result contains no 0x00.
size_t cobsEncode(const uint8_t* in, size_t len, uint8_t* out, size_t out_cap);

// Decodes `len` bytes (no delimiter) into `out`. Returns the decoded length, or -1 when the input
// holds a 0x00, a code byte runs past the end, or the result does not fit.
long cobsDecode(const uint8_t* in, size_t len, uint8_t* out, size_t out_cap);

} // namespace protocol
} // namespace evmc

#endif
