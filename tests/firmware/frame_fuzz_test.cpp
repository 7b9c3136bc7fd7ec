// A long random corpus over the frame decoder: it must never crash or overrun, and must accept a
// corrupted frame no more often than a 16-bit CRC allows (about 1 in 65,536 frames that reach the
// check), and never after a single bit error.
#include "evmc/protocol/frame.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace evmc::protocol;

namespace {

std::string key(uint8_t type, uint8_t seq, const uint8_t* p, uint8_t len)
{
    std::string k;
    k.push_back(static_cast<char>(type));
    k.push_back(static_cast<char>(seq));
    k.append(reinterpret_cast<const char*>(p), len);
    return k;
}

struct Corpus {
    std::vector<uint8_t> bytes;
    std::set<std::string> originals;
};

// Frames whose payload starts with a unique index, each corrupted in one of several ways.
Corpus corruptedFrames(std::mt19937& rng, int count, bool single_bit_in_data_only)
{
    Corpus c;
    for (int i = 0; i < count; ++i) {
        uint8_t payload[kMaxPayload];
        const uint8_t len = static_cast<uint8_t>(4 + rng() % (kMaxPayload - 3));
        std::memcpy(payload, &i, 4);
        for (uint8_t k = 4; k < len; ++k) payload[k] = static_cast<uint8_t>(rng() % 4 == 0 ? 0 : rng());
        const uint8_t type = static_cast<uint8_t>(rng()), seq = static_cast<uint8_t>(rng());
        c.originals.insert(key(type, seq, payload, len));
        uint8_t w[kMaxWireFrame];
        size_t n = encodeFrame(type, seq, payload, len, w, sizeof w);
        std::vector<uint8_t> f(w, w + n);
        if (single_bit_in_data_only) {
            // Flip one bit of a byte that is data, not a COBS code byte, and do not make a zero:
            // exactly one bit of the frame body changes.
            std::vector<size_t> data_at;
            size_t code_at = 1;
            for (size_t k = 1; k + 1 < f.size(); ++k) {
                if (k == code_at)
                    code_at = k + f[k];
                else
                    data_at.push_back(k);
            }
            if (data_at.empty()) continue;
            const size_t at = data_at[rng() % data_at.size()];
            uint8_t flipped = static_cast<uint8_t>(f[at] ^ (1u << (rng() % 8)));
            if (flipped == 0) continue;
            f[at] = flipped;
        } else {
            switch (rng() % 5) {
            case 0: // 1..4 random bit flips anywhere between the delimiters
                for (int b = 0, nb = 1 + static_cast<int>(rng() % 4); b < nb; ++b)
                    f[1 + rng() % (f.size() - 2)] ^= static_cast<uint8_t>(1u << (rng() % 8));
                break;
            case 1: // a byte dropped
                f.erase(f.begin() + static_cast<long>(1 + rng() % (f.size() - 2)));
                break;
            case 2: // a random byte inserted
                f.insert(f.begin() + static_cast<long>(1 + rng() % (f.size() - 2)), static_cast<uint8_t>(rng()));
                break;
            case 3: // truncated, then the next frame's delimiter
                f.resize(1 + rng() % (f.size() - 1));
                break;
            default: // a burst of random bytes overwriting a stretch
                for (size_t k = 1 + rng() % (f.size() - 2), e = std::min(f.size() - 1, k + 1 + rng() % 6); k < e; ++k)
                    f[k] = static_cast<uint8_t>(rng());
                break;
            }
        }
        c.bytes.insert(c.bytes.end(), f.begin(), f.end());
    }
    return c;
}

struct Outcome {
    long accepted_foreign = 0; // frames accepted that were never sent: false accepts
    long crc_checked = 0;      // frames that reached the CRC comparison
    long rejected = 0;
};

Outcome run(const std::vector<uint8_t>& bytes, const std::set<std::string>& originals)
{
    FrameDecoder d;
    Outcome o;
    for (uint8_t b : bytes) {
        const auto r = d.push(b);
        if (r == FrameDecoder::kFrameReady) {
            ++o.crc_checked;
            const Frame& f = d.frame();
            if (!originals.count(key(f.type, f.seq, f.payload, f.length))) ++o.accepted_foreign;
        } else if (r == FrameDecoder::kFrameRejected) {
            ++o.rejected;
            if (d.lastError() == kFrameErrorCrc) ++o.crc_checked;
        }
    }
    return o;
}

} // namespace

TEST(FrameFuzz, SingleBitErrorsAreAlwaysRejected)
{
    std::mt19937 rng(1234);
    const Corpus c = corruptedFrames(rng, 100000, true);
    const Outcome o = run(c.bytes, c.originals);
    EXPECT_EQ(o.accepted_foreign, 0);
    EXPECT_GT(o.rejected, 90000);
}

TEST(FrameFuzz, CorruptedFramesAcceptedNoMoreThanTheCrcOdds)
{
    std::mt19937 rng(99);
    const Corpus c = corruptedFrames(rng, 300000, false);
    const Outcome o = run(c.bytes, c.originals);
    // Expected false accepts: crc_checked / 65536 (about 4 here). Allow a generous Poisson margin.
    const double expected = static_cast<double>(o.crc_checked) / 65536.0;
    std::printf("corrupted corpus: %zu bytes, %ld frames reached the CRC, %ld false accepts (CRC odds: %.1f)\n",
                c.bytes.size(), o.crc_checked, o.accepted_foreign, expected);
    EXPECT_LE(static_cast<double>(o.accepted_foreign), 3.0 * expected + 6.0);
    EXPECT_GT(o.crc_checked, 50000);
}

TEST(FrameFuzz, RandomBytesNeverCrashAndRarelyPass)
{
    std::mt19937 rng(5);
    std::vector<uint8_t> bytes;
    bytes.reserve(4000000);
    while (bytes.size() < 4000000) {
        // Chunks of plausible frame length between delimiters, so that many reach the CRC.
        const size_t len = 1 + rng() % (kMaxEncodedBody + 20);
        for (size_t k = 0; k < len; ++k) bytes.push_back(static_cast<uint8_t>(1 + rng() % 255));
        bytes.push_back(0);
    }
    const Outcome o = run(bytes, {});
    const double expected = static_cast<double>(o.crc_checked) / 65536.0;
    std::printf("random corpus: %zu bytes, %ld frames reached the CRC, %ld accepted (CRC odds: %.1f)\n", bytes.size(),
                o.crc_checked, o.accepted_foreign, expected);
    EXPECT_LE(static_cast<double>(o.accepted_foreign), 3.0 * expected + 6.0);
}
