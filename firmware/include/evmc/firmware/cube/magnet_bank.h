// The cube's 12 electromagnets on two SX1509 expanders and six TB6612FNG bridges.
//
// Pin map (per expander: expander 0 carries magnets 1..6, expander 1 magnets 7..12):
//   magnet k (0..5 within the expander): IN1 = pin 2k, IN2 = pin 2k+1     -> pins 0..11
//   bridge b (0..2, magnets 2b and 2b+1): STBY = pin 12+b                  -> pins 12..14
//   every bridge's PWM input tied high (see tb6612fng.h); pin 15 unused.
// Polarity +1 drives IN1 (the coil's wiring makes that the +1 moment of docs/magnets.md).
#ifndef EVMC_FIRMWARE_CUBE_MAGNET_BANK_H
#define EVMC_FIRMWARE_CUBE_MAGNET_BANK_H

#include "evmc/firmware/cube/magnet_driver.h"
#include "evmc/firmware/drivers/sx1509.h"

namespace evmc {
namespace cube {

class MagnetBank : public MagnetDriver {
public:
    MagnetBank(drivers::Sx1509& first, drivers::Sx1509& second);
    // Initialises both expanders, every magnet off, bridges out of standby. False when an
    // expander does not answer; the magnets then stay off (STBY low).
    bool begin();
    void setMagnet(uint8_t magnet_id, int8_t polarity, uint8_t duty);
    void allOff();
    // I2C writes that failed since begin() (a loose expander must be visible, not silent).
    uint16_t failures() const { return failures_; }

private:
    drivers::Sx1509& expander(uint8_t magnet_index) { return magnet_index < 6 ? first_ : second_; }
    void check(bool ok)
    {
        if (!ok) ++failures_;
    }

    drivers::Sx1509& first_;
    drivers::Sx1509& second_;
    uint16_t failures_;
    bool ready_;
};

} // namespace cube
} // namespace evmc

#endif
