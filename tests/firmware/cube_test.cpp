// The cube logic: addressing, all-off, and the watchdog.
#include "evmc/protocol/command.h"
#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/cube/id_console.h"

#include <gtest/gtest.h>

#include <vector>

using namespace evmc;
using namespace evmc::protocol;

namespace {

struct RecordingMagnets : cube::MagnetDriver {
    void setMagnet(uint8_t m, int8_t p, uint8_t d) override { calls.push_back({m, p, d}); }
    void allOff() override { ++all_off; }
    struct Call {
        uint8_t magnet;
        int8_t polarity;
        uint8_t duty;
    };
    std::vector<Call> calls;
    int all_off = 0;
};

std::vector<uint8_t> payload(std::vector<RadioCommand> c)
{
    std::vector<uint8_t> p(kRadioPayloadBytes);
    writeRadioPayload(c.data(), static_cast<uint8_t>(c.size()), p.data());
    return p;
}

RadioCommand magnet(uint16_t cube, uint8_t m, int8_t pol, uint8_t duty = 255)
{
    RadioCommand c{};
    EXPECT_TRUE(encodeMagnetCommand(cube, m, pol, &c.word));
    c.duty = duty;
    return c;
}

RadioCommand control(uint8_t op, uint16_t cube)
{
    RadioCommand c{};
    EXPECT_TRUE(encodeControl(op, cube, &c.word));
    return c;
}

} // namespace

TEST(Cube, KeepsOnlyWhatIsAddressedToItsId)
{
    RecordingMagnets m;
    cube::CubeController c(m, 7);
    c.begin(0);
    const auto p = payload({magnet(7, 3, 1, 200), magnet(8, 4, -1), magnet(7, 12, -1, 90)});
    ASSERT_TRUE(c.onRadioPayload(p.data(), static_cast<uint8_t>(p.size()), 10));
    ASSERT_EQ(m.calls.size(), 2u);
    EXPECT_EQ(m.calls[0].magnet, 3);
    EXPECT_EQ(m.calls[0].duty, 200);
    EXPECT_EQ(m.calls[1].magnet, 12);
    EXPECT_EQ(m.calls[1].polarity, -1);
    EXPECT_EQ(c.polarity(3), 1);
    EXPECT_EQ(c.polarity(4), 0);
    EXPECT_TRUE(c.anyOn());
    // A new ID (stored, settable) changes what it keeps.
    c.setId(8);
    const auto q = payload({magnet(8, 4, -1)});
    ASSERT_TRUE(c.onRadioPayload(q.data(), static_cast<uint8_t>(q.size()), 20));
    EXPECT_EQ(m.calls.back().magnet, 4);
}

TEST(Cube, AllOffBroadcastAndAddressed)
{
    RecordingMagnets m;
    cube::CubeController c(m, 5);
    c.begin(0);
    const int at_begin = m.all_off;
    auto on = payload({magnet(5, 1, 1)});
    c.onRadioPayload(on.data(), kRadioPayloadBytes, 1);
    auto other = payload({control(kOpAllOff, 6)});
    c.onRadioPayload(other.data(), kRadioPayloadBytes, 2);
    EXPECT_EQ(m.all_off, at_begin);
    EXPECT_TRUE(c.anyOn());
    auto mine = payload({control(kOpAllOff, 5)});
    c.onRadioPayload(mine.data(), kRadioPayloadBytes, 3);
    EXPECT_EQ(m.all_off, at_begin + 1);
    EXPECT_FALSE(c.anyOn());
    c.onRadioPayload(on.data(), kRadioPayloadBytes, 4);
    auto all = payload({control(kOpAllOff, 0)});
    c.onRadioPayload(all.data(), kRadioPayloadBytes, 5);
    EXPECT_EQ(m.all_off, at_begin + 2);
    EXPECT_FALSE(c.anyOn());
}

TEST(Cube, DropsAPayloadWithAnUndecodableWord)
{
    RecordingMagnets m;
    cube::CubeController c(m, 2);
    c.begin(0);
    RadioCommand bad{static_cast<int16_t>((2 << 6) | (13 << 2) | 1), 255}; // magnet 13
    auto p = payload({magnet(2, 1, 1), bad});
    EXPECT_FALSE(c.onRadioPayload(p.data(), kRadioPayloadBytes, 1));
    EXPECT_TRUE(m.calls.empty());
    EXPECT_EQ(c.invalidPayloads(), 1);
}

TEST(Cube, WatchdogTurnsEveryMagnetOffWhenTheLinkDies)
{
    RecordingMagnets m;
    cube::CubeController c(m, 3, 200);
    c.begin(1000);
    auto on = payload({magnet(3, 2, 1), magnet(3, 9, -1)});
    ASSERT_TRUE(c.onRadioPayload(on.data(), kRadioPayloadBytes, 1000));
    // Keep-alives for others keep it alive: every valid payload counts.
    auto keep = payload({control(kOpKeepAlive, 0)});
    for (uint32_t t = 1020; t <= 1500; t += 20) {
        ASSERT_TRUE(c.onRadioPayload(keep.data(), kRadioPayloadBytes, t));
        c.tick(t + 1);
    }
    EXPECT_FALSE(c.watchdogTripped());
    EXPECT_TRUE(c.anyOn());
    const int before = m.all_off;
    // Noise does not feed it.
    std::vector<uint8_t> noise(kRadioPayloadBytes, 0x5A);
    EXPECT_FALSE(c.onRadioPayload(noise.data(), kRadioPayloadBytes, 1600));
    c.tick(1699);
    EXPECT_FALSE(c.watchdogTripped());
    c.tick(1700); // 200 ms after the last valid payload at 1500
    EXPECT_TRUE(c.watchdogTripped());
    EXPECT_EQ(m.all_off, before + 1);
    EXPECT_FALSE(c.anyOn());
    EXPECT_EQ(c.watchdogTrips(), 1);
    c.tick(1800); // once, not every tick
    EXPECT_EQ(m.all_off, before + 1);
    // The link comes back: the cube listens again, magnets stay off until commanded.
    ASSERT_TRUE(c.onRadioPayload(keep.data(), kRadioPayloadBytes, 1900));
    EXPECT_FALSE(c.watchdogTripped());
    EXPECT_FALSE(c.anyOn());
}

TEST(Cube, WatchdogIgnoresATickStampedBeforeTheLastPayload)
{
    RecordingMagnets m;
    cube::CubeController c(m, 3, 200);
    c.begin(100);
    auto keep = payload({control(kOpKeepAlive, 0)});
    ASSERT_TRUE(c.onRadioPayload(keep.data(), kRadioPayloadBytes, 501));
    c.tick(500); // the loop read the clock just before the payload came in
    EXPECT_FALSE(c.watchdogTripped());
    c.tick(701);
    EXPECT_TRUE(c.watchdogTripped());
}

TEST(Cube, WatchdogSurvivesTheMillisecondCounterWrapping)
{
    RecordingMagnets m;
    cube::CubeController c(m, 3, 200);
    const uint32_t t0 = 0xFFFFFF00u;
    c.begin(t0);
    c.tick(t0 + 150); // wraps past zero
    EXPECT_FALSE(c.watchdogTripped());
    c.tick(t0 + 200);
    EXPECT_TRUE(c.watchdogTripped());
}

TEST(CubeIdConsole, SetsAndQueriesTheStoredId)
{
    cube::IdConsole c;
    uint16_t id = 0;
    auto line = [&](const char* s) {
        cube::IdCommand r = cube::kIdNone;
        for (; *s; ++s) EXPECT_EQ(c.push(*s, &id), cube::kIdNone);
        r = c.push('\n', &id);
        return r;
    };
    EXPECT_EQ(line("ID 7"), cube::kIdSet);
    EXPECT_EQ(id, 7);
    EXPECT_EQ(line("id 511"), cube::kIdSet);
    EXPECT_EQ(id, 511);
    EXPECT_EQ(line("ID?"), cube::kIdQuery);
    EXPECT_EQ(line(""), cube::kIdNone);
    id = 3;
    for (const char* bad : {"ID 0", "ID 512", "ID 12a", "ID", "IX 4", "ID 1234", "ID  99999999999999"}) {
        EXPECT_EQ(line(bad), cube::kIdInvalid) << bad;
        EXPECT_EQ(id, 3) << bad;
    }
    EXPECT_EQ(line("ID 9"), cube::kIdSet); // fine again after a too-long line
}

// docs/protocol.md, section 3: "The cubes switch every magnet off when no valid radio payload has
// come for 200 ms (10 slots)". The documented number, not the code's constant, and the default
// watchdog (no length passed).
TEST(Cube, TheDefaultWatchdogIsTheDocumented200Ms)
{
    const uint32_t documented_ms = 200;
    RecordingMagnets m;
    cube::CubeController c(m, 3);
    c.begin(5000);
    auto on = payload({magnet(3, 4, 1)});
    ASSERT_TRUE(c.onRadioPayload(on.data(), kRadioPayloadBytes, 5000));
    c.tick(5000 + documented_ms - 1); // just inside
    EXPECT_FALSE(c.watchdogTripped());
    EXPECT_TRUE(c.anyOn());
    c.tick(5000 + documented_ms + 1); // just outside
    EXPECT_TRUE(c.watchdogTripped());
    EXPECT_FALSE(c.anyOn());
}
