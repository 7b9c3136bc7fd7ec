// The hardware interface (firmware/drivers/hal.h) over the Arduino core, for the AVR images only.
#ifndef EVMC_FIRMWARE_AVR_ARDUINO_HAL_H
#define EVMC_FIRMWARE_AVR_ARDUINO_HAL_H

#include "evmc/firmware/drivers/hal.h"

#include <Arduino.h>
#include <SPI.h>
#include <Wire.h>

namespace evmc {
namespace avr {

class ArduinoSpi : public hal::SpiBus {
public:
    explicit ArduinoSpi(uint8_t cs_pin) : cs_(cs_pin) {}
    void begin()
    {
        pinMode(cs_, OUTPUT);
        digitalWrite(cs_, HIGH);
        SPI.begin();
    }
    void select(bool active)
    {
        if (active) {
            // The nRF24L01 takes up to 10 MHz: 8 MHz is the fastest a 16 MHz AVR offers below it.
            SPI.beginTransaction(SPISettings(8000000, MSBFIRST, SPI_MODE0));
            digitalWrite(cs_, LOW);
        } else {
            digitalWrite(cs_, HIGH);
            SPI.endTransaction();
        }
    }
    uint8_t transfer(uint8_t out) { return SPI.transfer(out); }

private:
    uint8_t cs_;
};

class ArduinoPin : public hal::OutputPin {
public:
    explicit ArduinoPin(uint8_t pin) : pin_(pin) {}
    void begin()
    {
        pinMode(pin_, OUTPUT);
        digitalWrite(pin_, LOW);
    }
    void write(bool high) { digitalWrite(pin_, high ? HIGH : LOW); }

private:
    uint8_t pin_;
};

class ArduinoDelay : public hal::Delay {
public:
    void microseconds(uint16_t us)
    {
        // delayMicroseconds is exact only up to 16383 us.
        if (us >= 1000) delay(us / 1000);
        delayMicroseconds(us % 1000);
    }
};

class ArduinoI2c : public hal::I2cBus {
public:
    bool writeRegister(uint8_t device, uint8_t reg, uint8_t value)
    {
        Wire.beginTransmission(device);
        Wire.write(reg);
        Wire.write(value);
        return Wire.endTransmission() == 0;
    }
    bool readRegister(uint8_t device, uint8_t reg, uint8_t* value)
    {
        Wire.beginTransmission(device);
        Wire.write(reg);
        if (Wire.endTransmission(false) != 0) return false;
        if (Wire.requestFrom(device, static_cast<uint8_t>(1)) != 1) return false;
        *value = static_cast<uint8_t>(Wire.read());
        return true;
    }
};

// A push button to ground on an input with pull-up, debounced.
class Button {
public:
    explicit Button(uint8_t pin) : pin_(pin), stable_(false), last_raw_(false), changed_ms_(0) {}
    void begin() { pinMode(pin_, INPUT_PULLUP); }
    // True once per press.
    bool pressed(uint32_t now_ms)
    {
        const bool raw = digitalRead(pin_) == LOW;
        if (raw != last_raw_) {
            last_raw_ = raw;
            changed_ms_ = now_ms;
        }
        if (raw != stable_ && now_ms - changed_ms_ >= 30) {
            stable_ = raw;
            return stable_;
        }
        return false;
    }

private:
    uint8_t pin_;
    bool stable_;
    bool last_raw_;
    uint32_t changed_ms_;
};

// The radio settings both images share.
const uint8_t kRadioChannel = 76;
const uint8_t kRadioAddress[5] = {'E', 'V', 'M', 'C', '1'};
const uint8_t kPinRadioCe = 9;
const uint8_t kPinRadioCsn = 10;

} // namespace avr
} // namespace evmc

#endif
