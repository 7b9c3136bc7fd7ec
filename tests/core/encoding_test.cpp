#include "evmc/core/command_schedule.h"
#include "evmc/protocol/command.h"

#include <gtest/gtest.h>

#include <set>

using namespace evmc::protocol;

TEST(Encoding, RoundTripForEveryValidCommand)
{
    std::set<int16_t> words;
    for (uint16_t cube = 1; cube <= kMaxCubeId; ++cube)
        for (uint8_t magnet = 1; magnet <= 12; ++magnet)
            for (int8_t pol = -1; pol <= 1; ++pol) {
                int16_t w = 0;
                ASSERT_TRUE(encodeMagnetCommand(cube, magnet, pol, &w));
                ASSERT_GE(w, 0) << "magnet commands are non-negative";
                DecodedWord d;
                ASSERT_EQ(decodeWord(w, &d), kDecodeOk);
                ASSERT_FALSE(d.is_control);
                ASSERT_EQ(d.magnet.cube_id, cube);
                ASSERT_EQ(d.magnet.magnet_id, magnet);
                ASSERT_EQ(d.magnet.polarity, pol);
                words.insert(w);
            }
    EXPECT_EQ(words.size(), 511u * 12u * 3u); // all distinct
}

TEST(Encoding, ControlWordsRoundTrip)
{
    for (uint8_t op : {kOpAllOff, kOpKeepAlive})
        for (uint16_t cube = 0; cube <= kMaxCubeId; ++cube) {
            int16_t w = 0;
            ASSERT_TRUE(encodeControl(op, cube, &w));
            ASSERT_LT(w, 0);
            DecodedWord d;
            ASSERT_EQ(decodeWord(w, &d), kDecodeOk);
            ASSERT_TRUE(d.is_control);
            ASSERT_EQ(d.control.opcode, op);
            ASSERT_EQ(d.control.cube_id, cube);
        }
}

TEST(Encoding, InvalidArgumentsRejected)
{
    int16_t w = 1234;
    EXPECT_FALSE(encodeMagnetCommand(0, 1, 1, &w));
    EXPECT_FALSE(encodeMagnetCommand(512, 1, 1, &w));
    EXPECT_FALSE(encodeMagnetCommand(1, 0, 1, &w));
    EXPECT_FALSE(encodeMagnetCommand(1, 13, 1, &w));
    EXPECT_FALSE(encodeMagnetCommand(1, 1, 2, &w));
    EXPECT_FALSE(encodeMagnetCommand(1, 1, -2, &w));
    EXPECT_FALSE(encodeControl(7, 0, &w));
    EXPECT_FALSE(encodeControl(kOpAllOff, 512, &w));
    EXPECT_EQ(w, 1234) << "a rejected encode leaves the output alone";
}

TEST(Encoding, EveryWordDecodesOrIsRejectedAndReencodesIdentically)
{
    int ok = 0, rejected = 0;
    for (int v = -32768; v <= 32767; ++v) {
        DecodedWord d;
        const auto status = decodeWord(static_cast<int16_t>(v), &d);
        if (status != kDecodeOk) {
            ++rejected;
            continue;
        }
        ++ok;
        int16_t again = 0;
        if (d.is_control)
            ASSERT_TRUE(encodeControl(d.control.opcode, d.control.cube_id, &again));
        else
            ASSERT_TRUE(encodeMagnetCommand(d.magnet.cube_id, d.magnet.magnet_id, d.magnet.polarity, &again));
        ASSERT_EQ(again, static_cast<int16_t>(v));
    }
    EXPECT_EQ(ok, 511 * 12 * 3 + 2 * 512);
    EXPECT_EQ(ok + rejected, 65536);
}

TEST(Encoding, AssignmentsAboveTheAddressRangeHaveNoWord)
{
    evmc::core::MagnetAssignment a;
    a.cube_id = 512;
    a.magnet_id = 3;
    a.polarity = 1;
    EXPECT_FALSE(evmc::core::encodeAssignment(a).has_value());
    a.cube_id = 511;
    ASSERT_TRUE(evmc::core::encodeAssignment(a).has_value());
}
