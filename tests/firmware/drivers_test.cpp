// The drivers against datasheet-modelled fakes: the nRF24L01 broadcast path, the SX1509 outputs,
// the TB6612FNG truth table, and the cube's magnet bank pin map.
#include "fake_hardware.h"

#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/magnet_bank.h"
#include "evmc/firmware/drivers/nrf24l01.h"
#include "evmc/firmware/drivers/sx1509.h"
#include "evmc/firmware/drivers/tb6612fng.h"

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::drivers;

namespace {
const uint8_t kAddress[5] = {'E', 'V', 'M', 'C', '1'};
}

TEST(Nrf24l01, ConfiguresBroadcastWithoutAutoAckAndDeliversToEveryReceiver)
{
    fakes::Air air;
    fakes::FakeNrf24 tx_chip(air), rx1_chip(air), rx2_chip(air), other_channel(air);
    fakes::NoDelay delay;
    Nrf24l01 tx(tx_chip, tx_chip, delay), rx1(rx1_chip, rx1_chip, delay), rx2(rx2_chip, rx2_chip, delay),
        rx3(other_channel, other_channel, delay);
    ASSERT_TRUE(tx.begin(76, kAddress, protocol::kRadioPayloadBytes));
    ASSERT_TRUE(rx1.begin(76, kAddress, protocol::kRadioPayloadBytes));
    ASSERT_TRUE(rx2.begin(76, kAddress, protocol::kRadioPayloadBytes));
    ASSERT_TRUE(rx3.begin(77, kAddress, protocol::kRadioPayloadBytes));
    EXPECT_EQ(tx_chip.regs[nrf24::kEnAa][0], 0x00);
    EXPECT_EQ(tx_chip.regs[nrf24::kSetupRetr][0], 0x00);
    EXPECT_EQ(tx_chip.regs[nrf24::kRxPwP0][0], protocol::kRadioPayloadBytes);
    tx.startTransmitter();
    rx1.startReceiver();
    rx2.startReceiver();
    rx3.startReceiver();

    uint8_t payload[protocol::kRadioPayloadBytes] = {};
    payload[0] = 1;
    payload[1] = 0xAF;
    payload[3] = 200;
    uint8_t got[protocol::kRadioPayloadBytes] = {};
    EXPECT_FALSE(rx1.receive(got));
    ASSERT_TRUE(tx.send(payload));
    EXPECT_EQ(tx_chip.transmitted, 1);
    ASSERT_TRUE(rx1.receive(got));
    EXPECT_EQ(got[1], 0xAF);
    EXPECT_EQ(got[3], 200);
    EXPECT_FALSE(rx1.receive(got)); // the FIFO is empty again
    ASSERT_TRUE(rx2.receive(got));
    EXPECT_FALSE(rx3.receive(got)); // another channel hears nothing
    // The TX_DS flag was cleared, so the next send waits for its own.
    EXPECT_EQ(tx_chip.regs[nrf24::kStatus][0] & nrf24::kTxDs, 0);
}

TEST(Nrf24l01, ReportsAnAbsentChipAndABadWidth)
{
    struct DeadBus : hal::SpiBus, hal::OutputPin {
        void select(bool) override {}
        uint8_t transfer(uint8_t) override { return 0xFF; } // MISO floating high
        void write(bool) override {}
    } dead;
    fakes::NoDelay delay;
    Nrf24l01 radio(dead, dead, delay);
    EXPECT_FALSE(radio.begin(76, kAddress, 25));
    fakes::Air air;
    fakes::FakeNrf24 chip(air);
    Nrf24l01 ok(chip, chip, delay);
    EXPECT_FALSE(ok.begin(76, kAddress, 33));
    EXPECT_FALSE(ok.begin(126, kAddress, 25));
}

TEST(Nrf24l01, SendFailsWhenTheChipNeverConfirms)
{
    fakes::Air air;
    fakes::FakeNrf24 chip(air);
    fakes::NoDelay delay;
    Nrf24l01 tx(chip, chip, delay);
    ASSERT_TRUE(tx.begin(76, kAddress, 25));
    // Not powered up (startTransmitter not called): nothing goes out, TX_DS never comes.
    uint8_t payload[25] = {1};
    EXPECT_FALSE(tx.send(payload));
    EXPECT_EQ(chip.transmitted, 0);
}

TEST(Sx1509, ResetsToLowPushPullOutputsAndDrivesLevelsAndPwm)
{
    fakes::FakeSx1509Bus bus;
    bus.attach(0x3E);
    Sx1509 x(bus, 0x3E);
    ASSERT_TRUE(x.begin());
    for (uint8_t p = 0; p < 16; ++p) EXPECT_EQ(bus.output(0x3E, p), 0) << "pin " << int(p);
    ASSERT_TRUE(x.setLevel(3, true));
    EXPECT_EQ(bus.output(0x3E, 3), 255);
    ASSERT_TRUE(x.setPwm(9, 100));
    EXPECT_EQ(bus.output(0x3E, 9), 100);
    ASSERT_TRUE(x.setPwm(14, 1));
    EXPECT_EQ(bus.output(0x3E, 14), 1);
    ASSERT_TRUE(x.setPwm(9, 0));
    EXPECT_EQ(bus.output(0x3E, 9), 0);
    ASSERT_TRUE(x.setPwm(3, 255));
    EXPECT_EQ(bus.output(0x3E, 3), 255);
    EXPECT_FALSE(x.setLevel(16, true));
}

TEST(Sx1509, IntensityRegistersFollowTheDatasheetMap)
{
    const uint8_t expected[16] = {0x2A, 0x2D, 0x30, 0x33, 0x36, 0x3B, 0x40, 0x45,
                                  0x4A, 0x4D, 0x50, 0x53, 0x56, 0x5B, 0x60, 0x65};
    for (uint8_t p = 0; p < 16; ++p) EXPECT_EQ(sx1509::intensityRegister(p), expected[p]);
}

TEST(Sx1509, AnAbsentDeviceFailsBegin)
{
    fakes::FakeSx1509Bus bus;
    Sx1509 x(bus, 0x3F);
    EXPECT_FALSE(x.begin());
}

TEST(Tb6612, TruthTableWithPwmOnTheInputs)
{
    BridgeInputs f = tb6612Inputs(1, 200);
    EXPECT_EQ(f.in1_duty, 200);
    EXPECT_EQ(f.in2_duty, 0);
    BridgeInputs r = tb6612Inputs(-1, 255);
    EXPECT_EQ(r.in1_duty, 0);
    EXPECT_EQ(r.in2_duty, 255);
    BridgeInputs off = tb6612Inputs(0, 255);
    EXPECT_EQ(off.in1_duty, 0);
    EXPECT_EQ(off.in2_duty, 0);
    // Never both inputs high (short brake) for any command.
    for (int p = -1; p <= 1; ++p)
        for (int d = 0; d < 256; ++d) {
            const BridgeInputs b = tb6612Inputs(static_cast<int8_t>(p), static_cast<uint8_t>(d));
            EXPECT_TRUE(b.in1_duty == 0 || b.in2_duty == 0);
        }
}

TEST(MagnetBank, MapsEveryMagnetToItsBridgeInputs)
{
    fakes::FakeSx1509Bus bus;
    bus.attach(0x3E);
    bus.attach(0x3F);
    Sx1509 a(bus, 0x3E), b(bus, 0x3F);
    cube::MagnetBank bank(a, b);
    ASSERT_TRUE(bank.begin());
    for (uint8_t stby = 12; stby < 15; ++stby) {
        EXPECT_EQ(bus.output(0x3E, stby), 255);
        EXPECT_EQ(bus.output(0x3F, stby), 255);
    }
    for (uint8_t m = 1; m <= 12; ++m) {
        const uint8_t dev = m <= 6 ? 0x3E : 0x3F;
        const uint8_t in1 = static_cast<uint8_t>(2 * ((m - 1) % 6));
        bank.setMagnet(m, 1, 180);
        EXPECT_EQ(bus.output(dev, in1), 180) << "magnet " << int(m);
        EXPECT_EQ(bus.output(dev, in1 + 1), 0);
        bank.setMagnet(m, -1, 255);
        EXPECT_EQ(bus.output(dev, in1), 0);
        EXPECT_EQ(bus.output(dev, in1 + 1), 255);
    }
    bank.allOff();
    for (uint8_t p = 0; p < 12; ++p) {
        EXPECT_EQ(bus.output(0x3E, p), 0);
        EXPECT_EQ(bus.output(0x3F, p), 0);
    }
    EXPECT_EQ(bank.failures(), 0);
}

TEST(MagnetBank, StaysInStandbyWhenAnExpanderIsMissing)
{
    fakes::FakeSx1509Bus bus;
    bus.attach(0x3E);
    Sx1509 a(bus, 0x3E), b(bus, 0x3F);
    cube::MagnetBank bank(a, b);
    EXPECT_FALSE(bank.begin());
    bank.setMagnet(1, 1, 255);
    EXPECT_EQ(bus.output(0x3E, 0), 0);  // refused: not ready
    EXPECT_EQ(bus.output(0x3E, 12), 0); // STBY low
}

TEST(Nrf24l01, SendFailsWhenTheChipIsGoneAfterBegin)
{
    // Unplugged after configuring: MISO floats high and STATUS reads 0xFF, whose TX_DS bit is set.
    // That must not count as a confirmed send.
    fakes::Air air;
    fakes::FakeNrf24 chip(air);
    fakes::NoDelay delay;
    Nrf24l01 tx(chip, chip, delay);
    ASSERT_TRUE(tx.begin(76, kAddress, 25));
    tx.startTransmitter();
    uint8_t payload[25] = {1};
    EXPECT_TRUE(tx.send(payload));
    chip.absent = true;
    EXPECT_FALSE(tx.send(payload));
    EXPECT_EQ(chip.transmitted, 1);
}
