// What the cube logic needs from its magnet hardware: set one magnet, switch all off. MagnetBank
// implements it over the SX1509s and TB6612FNGs; the tests and the emulator record the calls.
#ifndef EVMC_FIRMWARE_CUBE_MAGNET_DRIVER_H
#define EVMC_FIRMWARE_CUBE_MAGNET_DRIVER_H

#include <stdint.h>

namespace evmc {
namespace cube {

class MagnetDriver {
public:
    // magnet_id 1..12, polarity -1/0/+1, duty 0..255.
    virtual void setMagnet(uint8_t magnet_id, int8_t polarity, uint8_t duty) = 0;
    virtual void allOff() = 0;

protected:
    ~MagnetDriver() {}
};

} // namespace cube
} // namespace evmc

#endif
