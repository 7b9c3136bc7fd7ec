// The cube image: an Arduino Nano with an nRF24L01 on SPI (CE D9, CSN D10), two SX1509 expanders
// on I2C (0x3E, 0x3F) driving six TB6612FNG bridges (pin map: firmware/cube/magnet_bank.h). The
// cube ID lives in EEPROM and is set over USB serial ("ID 7", 115200 baud).
#include "arduino_hal.h"

#include <EEPROM.h>

#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/cube/id_console.h"
#include "evmc/firmware/cube/magnet_bank.h"
#include "evmc/firmware/drivers/nrf24l01.h"
#include "evmc/firmware/drivers/sx1509.h"

namespace {

using namespace evmc;

// EEPROM layout: a marker byte, then the ID (little endian). A blank EEPROM reads 0xFF.
const int kEepromMarker = 0;
const int kEepromId = 1;
const uint8_t kMarker = 0xE5;

uint16_t loadId()
{
    if (EEPROM.read(kEepromMarker) != kMarker) return 1;
    const uint16_t id = static_cast<uint16_t>(EEPROM.read(kEepromId) | (EEPROM.read(kEepromId + 1) << 8));
    return id >= 1 && id <= protocol::kMaxCubeId ? id : 1;
}

void saveId(uint16_t id)
{
    EEPROM.update(kEepromId, static_cast<uint8_t>(id & 0xFF));
    EEPROM.update(kEepromId + 1, static_cast<uint8_t>(id >> 8));
    EEPROM.update(kEepromMarker, kMarker);
}

avr::ArduinoSpi spi(avr::kPinRadioCsn);
avr::ArduinoPin ce(avr::kPinRadioCe);
avr::ArduinoDelay delays;
drivers::Nrf24l01 radio(spi, ce, delays);
avr::ArduinoI2c i2c;
drivers::Sx1509 expander_a(i2c, 0x3E);
drivers::Sx1509 expander_b(i2c, 0x3F);
cube::MagnetBank magnets(expander_a, expander_b);
cube::CubeController controller(magnets, 1);
cube::IdConsole console;

void printId()
{
    Serial.print(F("ID "));
    Serial.println(controller.id());
}

} // namespace

void setup()
{
    Serial.begin(115200);
    Wire.begin();
    Wire.setClock(400000);
    spi.begin();
    ce.begin();
    delay(100); // power-on resets of the radio and the expanders
    if (!magnets.begin()) Serial.println(F("error: SX1509 expander missing; magnets stay off"));
    if (!radio.begin(avr::kRadioChannel, avr::kRadioAddress, protocol::kRadioPayloadBytes))
        Serial.println(F("error: nRF24L01 not answering"));
    radio.startReceiver();
    controller.setId(loadId());
    controller.begin(millis());
    printId();
}

void loop()
{
    uint8_t payload[protocol::kRadioPayloadBytes];
    while (radio.receive(payload)) controller.onRadioPayload(payload, protocol::kRadioPayloadBytes, millis());
    controller.tick(millis());
    while (Serial.available() > 0) {
        uint16_t id = 0;
        const cube::IdCommand c = console.push(static_cast<char>(Serial.read()), &id);
        if (c == cube::kIdSet) {
            saveId(id);
            controller.setId(id);
            printId();
        } else if (c == cube::kIdQuery) {
            printId();
        } else if (c == cube::kIdInvalid) {
            Serial.println(F("error: use 'ID n' with n from 1 to 511, or 'ID?'"));
        }
    }
}
