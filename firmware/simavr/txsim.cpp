// evmc-txsim: the real transmitter image (evmc-transmitter.elf) running in simavr, its UART on a
// pseudo-terminal, its nRF24L01 replaced by a register-level model on the simulated SPI bus, and
// N cubes (the host build of CubeController) listening to what it transmits. Records magnet
// changes and events in the same CSV formats as evmc-txemu, on the simulated clock, paced to
// real time so the host's timeouts mean what they mean with hardware.
//
//   evmc-txsim ELF [--link PATH] [--cubes N] [--record FILE] [--events FILE] [--duration S]
extern "C" {
#include <avr_ioport.h>
#include <avr_spi.h>
#include <avr_uart.h>
#include <uart_pty.h>
#include <sim_avr.h>
#include <sim_elf.h>
}

#include "firmware/common/frame.h"
#include "firmware/common/messages.h"
#include "firmware/cube/cube_controller.h"
#include "firmware/drivers/nrf24l01.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

using namespace evmc;

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

avr_t* g_avr = nullptr;
std::FILE* g_record = nullptr;
std::FILE* g_events = nullptr;

std::uint32_t simMs() { return static_cast<std::uint32_t>(g_avr->cycle / (g_avr->frequency / 1000)); }

void event(const char* what, const std::string& detail)
{
    if (!g_events) return;
    std::fprintf(g_events, "%u,%s,%s\n", simMs(), what, detail.c_str());
    std::fflush(g_events);
}

struct Magnets : cube::MagnetDriver {
    int cube = 0;
    std::int8_t polarity[12] = {};
    std::uint8_t duty[12] = {};
    void setMagnet(std::uint8_t m, std::int8_t p, std::uint8_t d) override
    {
        if (m < 1 || m > 12) return;
        if (p == 0) d = 0;
        if (polarity[m - 1] == p && duty[m - 1] == d) return;
        polarity[m - 1] = p;
        duty[m - 1] = d;
        if (g_record) {
            std::fprintf(g_record, "%u,%d,%d,%d,%d\n", simMs(), cube, m, p, d);
            std::fflush(g_record);
        }
    }
    void allOff() override
    {
        for (std::uint8_t m = 1; m <= 12; ++m) setMagnet(m, 0, 0);
    }
};

std::vector<std::unique_ptr<Magnets>> g_magnets;
std::vector<std::unique_ptr<cube::CubeController>> g_cubes;

// The nRF24L01 as the transmitter's SPI master sees it: registers, the TX payload, CE.
struct RadioModel {
    std::uint8_t regs[32][5] = {};
    bool selected = false;
    int index = 0;
    std::uint8_t cmd = 0;
    std::vector<std::uint8_t> staged, tx;
    bool ce = false;

    std::uint8_t status() const { return static_cast<std::uint8_t>((regs[drivers::nrf24::kStatus][0] & 0x70) | 0x0E); }
    void select(bool on)
    {
        if (on) {
            selected = true;
            index = 0;
            staged.clear();
            return;
        }
        if (!selected) return;
        selected = false;
        using namespace drivers::nrf24;
        if (cmd == kCmdWTxPayload) tx = staged;
        if (cmd == kCmdFlushTx) tx.clear();
        if ((cmd & 0xE0) == kCmdWRegister) {
            const std::uint8_t reg = cmd & 0x1F;
            if (reg == kStatus && !staged.empty()) regs[reg][0] = static_cast<std::uint8_t>(regs[reg][0] & ~(staged[0] & 0x70));
            else
                for (std::size_t i = 0; i < staged.size() && i < 5; ++i) regs[reg][i] = staged[i];
        }
    }
    std::uint8_t transfer(std::uint8_t b)
    {
        if (!selected) return 0xFF;
        if (index++ == 0) {
            cmd = b;
            return status();
        }
        if ((cmd & 0xE0) == drivers::nrf24::kCmdRRegister) return regs[cmd & 0x1F][std::min(index - 2, 4)];
        staged.push_back(b);
        return 0;
    }
    void setCe(bool high)
    {
        const bool rising = high && !ce;
        ce = high;
        using namespace drivers::nrf24;
        if (rising && (regs[kConfig][0] & kPwrUp) && !(regs[kConfig][0] & kPrimRx) && !tx.empty()) {
            if (tx.size() == protocol::kRadioPayloadBytes)
                for (auto& c : g_cubes) c->onRadioPayload(tx.data(), protocol::kRadioPayloadBytes, simMs());
            tx.clear();
            regs[kStatus][0] |= kTxDs;
        }
    }
};

RadioModel g_radio;
avr_irq_t* g_spi_in = nullptr;
protocol::FrameDecoder g_host_spy, g_device_spy;

void onSpiOut(avr_irq_t*, uint32_t value, void*) { avr_raise_irq(g_spi_in, g_radio.transfer(static_cast<std::uint8_t>(value))); }
void onCsn(avr_irq_t*, uint32_t value, void*) { g_radio.select(value == 0); }
void onCe(avr_irq_t*, uint32_t value, void*) { g_radio.setCe(value != 0); }

const char* typeName(std::uint8_t t)
{
    using namespace protocol;
    switch (t) {
    case kMsgPing: return "ping";
    case kMsgStatus: return "status";
    case kMsgSchedule: return "schedule";
    case kMsgCommands: return "commands";
    case kMsgArm: return "arm";
    case kMsgTrigger: return "trigger";
    case kMsgAbort: return "abort";
    case kMsgAllOff: return "all-off";
    case kMsgClear: return "clear";
    default: return "unknown";
    }
}

std::uint8_t g_last_state = protocol::kStateIdle;

// Bytes into the AVR's UART: the host's frames, for the events log.
void onUartIn(avr_irq_t*, uint32_t value, void*)
{
    if (g_host_spy.push(static_cast<std::uint8_t>(value)) == protocol::FrameDecoder::kFrameReady)
        event("frame", std::string(typeName(g_host_spy.frame().type)) + " seq " + std::to_string(g_host_spy.frame().seq));
}

// Bytes out of it: the transmitter's answers tell its state.
void onUartOut(avr_irq_t*, uint32_t value, void*)
{
    if (g_device_spy.push(static_cast<std::uint8_t>(value)) != protocol::FrameDecoder::kFrameReady) return;
    const protocol::Frame& f = g_device_spy.frame();
    std::uint8_t state = g_last_state;
    protocol::AckPayload a{};
    protocol::StatusReport s{};
    if (f.type == protocol::kMsgAck && protocol::readAck(f.payload, f.length, &a)) state = a.state;
    else if (f.type == protocol::kMsgStatusReport && protocol::readStatus(f.payload, f.length, &s)) state = s.state;
    if (state != g_last_state) {
        g_last_state = state;
        event("state", state == protocol::kStateIdle ? "idle" : state == protocol::kStateArmed ? "armed" : "running");
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
        std::fprintf(argc < 2 ? stderr : stdout, "Usage: evmc-txsim ELF [--link PATH] [--cubes N] [--record FILE] [--events FILE] [--duration S]\n");
        return argc < 2 ? 2 : 0;
    }
    const char* elf = argv[1];
    std::string link, record, events;
    int cubes = 8;
    double duration_s = 0;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "evmc-txsim: %s needs a value\n", a.c_str());
            return 2;
        }
        const char* v = argv[++i];
        if (a == "--link") link = v;
        else if (a == "--record") record = v;
        else if (a == "--events") events = v;
        else if (a == "--cubes") cubes = std::atoi(v);
        else if (a == "--duration") duration_s = std::atof(v);
        else {
            std::fprintf(stderr, "evmc-txsim: unknown option '%s'\n", a.c_str());
            return 2;
        }
    }
    if (cubes < 1 || cubes > 511) {
        std::fprintf(stderr, "evmc-txsim: --cubes must be 1..511\n");
        return 2;
    }
    elf_firmware_t fw{};
    if (elf_read_firmware(elf, &fw) != 0) {
        std::fprintf(stderr, "evmc-txsim: cannot read %s\n", elf);
        return 2;
    }
    g_avr = avr_make_mcu_by_name("atmega328p");
    if (!g_avr) return 3;
    avr_init(g_avr);
    g_avr->frequency = 16000000;
    avr_load_firmware(g_avr, &fw);
    g_avr->frequency = 16000000;

    if (!record.empty()) {
        g_record = std::fopen(record.c_str(), "w");
        if (!g_record) return 2;
        std::fprintf(g_record, "time_ms,cube,magnet,polarity,duty\n");
        std::fflush(g_record);
    }
    if (!events.empty()) {
        g_events = std::fopen(events.c_str(), "w");
        if (!g_events) return 2;
        std::fprintf(g_events, "time_ms,event,detail\n");
        std::fflush(g_events);
    }
    for (int id = 1; id <= cubes; ++id) {
        g_magnets.push_back(std::make_unique<Magnets>());
        g_magnets.back()->cube = id;
        g_cubes.push_back(std::make_unique<cube::CubeController>(*g_magnets.back(), static_cast<std::uint16_t>(id)));
        g_cubes.back()->begin(0);
    }

    g_spi_in = avr_io_getirq(g_avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_OUTPUT), onSpiOut, nullptr);
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 2), onCsn, nullptr);  // D10
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 1), onCe, nullptr);   // D9
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), onUartIn, nullptr);
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), onUartOut, nullptr);

    static uart_pty_t pty;
    uart_pty_init(g_avr, &pty);
    uart_pty_connect(&pty, '0');
    if (!link.empty()) {
        ::unlink(link.c_str());
        if (::symlink(pty.pty.slavename, link.c_str()) != 0) {
            std::fprintf(stderr, "evmc-txsim: cannot link %s\n", link.c_str());
            return 3;
        }
    }
    std::printf("%s\n", pty.pty.slavename);
    std::fflush(stdout);

    std::signal(SIGTERM, onSignal);
    std::signal(SIGINT, onSignal);
    const auto start = std::chrono::steady_clock::now();
    std::uint32_t last_ms = 0;
    int state = cpu_Running;
    while (!g_stop && state != cpu_Done && state != cpu_Crashed) {
        state = avr_run(g_avr);
        const std::uint32_t t = simMs();
        if (t == last_ms) continue;
        last_ms = t;
        for (auto& c : g_cubes) c->tick(t);
        if (duration_s > 0 && t >= duration_s * 1000) break;
        // Real-time pacing: never run ahead of the wall clock (millis() would outrun the host).
        const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (t > wall_ms + 1) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>((t - wall_ms) * 1000)));
    }
    if (state == cpu_Crashed) std::fprintf(stderr, "evmc-txsim: the firmware crashed at %u ms\n", simMs());
    if (!link.empty()) ::unlink(link.c_str());
    if (g_record) std::fclose(g_record);
    if (g_events) std::fclose(g_events);
    // Not uart_pty_stop(): it joins the pty thread, which can sit in select() for good. The
    // process exit ends it.
    std::fflush(stdout);
    std::_Exit(state == cpu_Crashed ? 3 : 0);
}
