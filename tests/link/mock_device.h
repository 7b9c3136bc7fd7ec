// The transmitter logic (TransmitterController) behind a MockPort, on the wall clock: the device
// end of the link tests.
#pragma once

#include "evmc/link/mock_port.h"

#include "evmc/protocol/command.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

#include <QElapsedTimer>
#include <QTimer>

#include <random>
#include <vector>

namespace evmc::test {

using evmc::app::link::MockPort;

struct Device : transmitter::RadioSink, transmitter::HostSink {
    explicit Device(MockPort& p) : port(p), tx(*this, *this)
    {
        clock.start();
        tx.begin(0);
        port.device = [this](const QByteArray& bytes) {
            if (clock.elapsed() < boot_ms) return; // the bootloader ignores what it is sent
            for (char c : bytes) {
                if (corrupt_to_device > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < corrupt_to_device) {
                    c = static_cast<char>(c ^ (1 << (rng() % 8)));
                    ++corrupted;
                }
                tx.onHostByte(static_cast<uint8_t>(c), static_cast<uint32_t>(clock.elapsed()));
            }
        };
        timer.setInterval(2);
        QObject::connect(&timer, &QTimer::timeout, [this] { tx.tick(static_cast<uint32_t>(clock.elapsed())); });
        timer.start();
    }
    bool send(const uint8_t* p) override
    {
        protocol::RadioCommand c[protocol::kMaxRadioCommands];
        const uint8_t n = protocol::readRadioPayload(p, protocol::kRadioPayloadBytes, c);
        for (uint8_t i = 0; i < n; ++i) {
            protocol::DecodedWord d;
            protocol::decodeWord(c[i].word, &d);
            if (!d.is_control)
                radioed.push_back(c[i].word);
            else if (d.control.opcode == protocol::kOpAllOff)
                ++all_offs;
        }
        return radio_ok;
    }
    void write(const uint8_t* d, uint8_t n) override
    {
        if (drop_replies > 0) {
            --drop_replies;
            return;
        }
        const QByteArray bytes(reinterpret_cast<const char*>(d), n);
        QTimer::singleShot(reply_delay_ms, &port, [this, bytes] { port.deliver(bytes); });
    }
    MockPort& port;
    transmitter::TransmitterController tx;
    QElapsedTimer clock;
    QTimer timer;
    qint64 boot_ms = 0;
    int drop_replies = 0;
    int reply_delay_ms = 0;       // a slow link: every answer arrives this late
    std::vector<int16_t> radioed; // magnet commands, in the order they went out
    int all_offs = 0;
    bool radio_ok = true;         // false: the radio does not confirm its sends
    double corrupt_to_device = 0; // probability a byte from the host has a bit flipped
    int corrupted = 0;
    std::mt19937 rng{7};
};

// Runs the event loop (sleeping between events, so CPU measurements see only the code under
// test) until cond() holds or the time is up.
} // namespace evmc::test
