// The cube's ID is stored in EEPROM and set over the cube's own USB serial port, one line at a
// time: "ID 7" stores 7, "ID?" asks. C++11, no standard library.
#ifndef EVMC_FIRMWARE_CUBE_ID_CONSOLE_H
#define EVMC_FIRMWARE_CUBE_ID_CONSOLE_H

#include <stdint.h>

namespace evmc {
namespace cube {

enum IdCommand { kIdNone = 0, kIdQuery = 1, kIdSet = 2, kIdInvalid = 3 };

// Collects bytes into lines (CR or LF ends one; longer than 15 characters is invalid).
class IdConsole {
public:
    IdConsole() : fill_(0), overflow_(false) {}
    // Returns what a finished line asked for; *id is set for kIdSet (1..511).
    IdCommand push(char c, uint16_t* id);

private:
    char line_[16];
    uint8_t fill_;
    bool overflow_;
};

IdCommand parseIdLine(const char* line, uint16_t* id);

} // namespace cube
} // namespace evmc

#endif
