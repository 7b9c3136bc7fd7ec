// The transmitter image: an Arduino Nano with an nRF24L01 on SPI (CE D9, CSN D10), a trigger
// button on D2 and a power-down button on D3 (to ground). USB serial at 115200 baud to the host.
#include "arduino_hal.h"

#include "evmc/protocol/messages.h"
#include "evmc/firmware/drivers/nrf24l01.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

namespace {

using namespace evmc;

class SerialHost : public transmitter::HostSink {
public:
    void write(const uint8_t* data, uint8_t length) { Serial.write(data, length); }
};

class RadioOut : public transmitter::RadioSink {
public:
    explicit RadioOut(drivers::Nrf24l01& r) : radio_(r), ok_(false) {}
    void setReady(bool ok) { ok_ = ok; }
    // An absent radio shows as radio_failures in the status the host reads.
    bool send(const uint8_t* payload) { return ok_ && radio_.send(payload); }

private:
    drivers::Nrf24l01& radio_;
    bool ok_;
};

avr::ArduinoSpi spi(avr::kPinRadioCsn);
avr::ArduinoPin ce(avr::kPinRadioCe);
avr::ArduinoDelay delays;
drivers::Nrf24l01 radio(spi, ce, delays);
RadioOut radio_out(radio);
SerialHost host;
transmitter::TransmitterController controller(radio_out, host);
avr::Button trigger_button(2);
avr::Button power_down_button(3);

} // namespace

void setup()
{
    Serial.begin(115200);
    spi.begin();
    ce.begin();
    trigger_button.begin();
    power_down_button.begin();
    delay(100); // the nRF24L01's power-on reset
    radio_out.setReady(radio.begin(avr::kRadioChannel, avr::kRadioAddress, protocol::kRadioPayloadBytes));
    radio.startTransmitter();
    controller.begin(millis());
}

void loop()
{
    while (Serial.available() > 0) controller.onHostByte(static_cast<uint8_t>(Serial.read()), millis());
    const uint32_t now = millis();
    if (trigger_button.pressed(now)) controller.pressTrigger(now);
    if (power_down_button.pressed(now)) controller.pressPowerDown();
    controller.tick(now);
}
