#include "evmc/firmware/cube/id_console.h"

#include "evmc/protocol/command.h"

namespace evmc {
namespace cube {

IdCommand parseIdLine(const char* s, uint16_t* id)
{
    while (*s == ' ') ++s;
    if (*s == 0) return kIdNone;
    if ((s[0] != 'I' && s[0] != 'i') || (s[1] != 'D' && s[1] != 'd')) return kIdInvalid;
    s += 2;
    if (*s == '?' && s[1] == 0) return kIdQuery;
    if (*s != ' ') return kIdInvalid;
    while (*s == ' ') ++s;
    uint16_t v = 0;
    uint8_t digits = 0;
    while (*s >= '0' && *s <= '9') {
        v = static_cast<uint16_t>(v * 10 + (*s - '0'));
        if (++digits > 3) return kIdInvalid;
        ++s;
    }
    while (*s == ' ') ++s;
    if (digits == 0 || *s != 0 || v < 1 || v > protocol::kMaxCubeId) return kIdInvalid;
    *id = v;
    return kIdSet;
}

IdCommand IdConsole::push(char c, uint16_t* id)
{
    if (c == '\r' || c == '\n') {
        line_[fill_] = 0;
        const bool overflow = overflow_;
        fill_ = 0;
        overflow_ = false;
        if (overflow) return kIdInvalid;
        return parseIdLine(line_, id);
    }
    if (fill_ < sizeof(line_) - 1)
        line_[fill_++] = c;
    else
        overflow_ = true;
    return kIdNone;
}

} // namespace cube
} // namespace evmc
