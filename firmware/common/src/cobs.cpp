#include "evmc/protocol/cobs.h"

namespace evmc {
namespace protocol {

size_t cobsEncode(const uint8_t* in, size_t len, uint8_t* out, size_t out_cap)
{
    if (out_cap < cobsMaxEncodedSize(len)) return 0;
    size_t code_at = 0; // where the current block's code byte goes
    size_t o = 1;
    uint8_t code = 1;
    for (size_t i = 0; i < len; ++i) {
        if (in[i] == 0) {
            out[code_at] = code;
            code_at = o++;
            code = 1;
        } else {
            out[o++] = in[i];
            ++code;
            if (code == 0xFF) {
                out[code_at] = code;
                code_at = o++;
                code = 1;
            }
        }
    }
    out[code_at] = code;
    return o;
}

long cobsDecode(const uint8_t* in, size_t len, uint8_t* out, size_t out_cap)
{
    size_t i = 0;
    size_t o = 0;
    while (i < len) {
        const uint8_t code = in[i++];
        if (code == 0) return -1;
        for (uint8_t k = 1; k < code; ++k) {
            if (i >= len) return -1;
            if (in[i] == 0) return -1;
            if (o >= out_cap) return -1;
            out[o++] = in[i++];
        }
        // A block shorter than 254 data bytes stands for a zero, except at the very end.
        if (code != 0xFF && i < len) {
            if (o >= out_cap) return -1;
            out[o++] = 0;
        }
    }
    return static_cast<long>(o);
}

} // namespace protocol
} // namespace evmc
