// evmc-txsim: the real transmitter image (evmc-transmitter.elf) running in simavr, its UART on a
// pseudo-terminal, its nRF24L01 replaced by a register-level model on the simulated SPI bus (CSN
// D10, CE D9). What it transmits reaches N cubes: host builds of CubeController, or, with
// --cube-elf, the real cube image itself in simavr (its ID preset in EEPROM, its two SX1509s
// modelled on the simulated I2C bus, magnet states read from the modelled pins). Records magnet
// changes and events in evmc-txemu's CSV formats on the simulated clock, paced so that it never
// runs ahead of the wall clock (the host's timeouts keep their meaning).
//
//   evmc-txsim ELF [--link PATH] [--cubes N] [--cube-elf ELF] [--record FILE] [--events FILE]
//              [--duration S]
extern "C" {
#include <avr_eeprom.h>
#include <avr_ioport.h>
#include <avr_spi.h>
#include <avr_twi.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <uart_pty.h>
}

#include "evmc/chipmodels/nrf24l01_model.h"
#include "evmc/chipmodels/sx1509_model.h"
#include "evmc/protocol/frame.h"
#include "evmc/protocol/message_names.h"
#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/drivers/tb6612fng.h"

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

std::FILE* g_record = nullptr;
std::FILE* g_events = nullptr;
std::uint32_t g_now_ms = 0; // the simulated clock (the transmitter's)

void event(const char* what, const std::string& detail)
{
    if (!g_events) return;
    std::fprintf(g_events, "%u,%s,%s\n", g_now_ms, what, detail.c_str());
    std::fflush(g_events);
}

void recordChange(int cube, int magnet, int polarity, int duty)
{
    if (!g_record) return;
    std::fprintf(g_record, "%u,%d,%d,%d,%d\n", g_now_ms, cube, magnet, polarity, duty);
    std::fflush(g_record);
}

// Change detection shared by both kinds of cube.
struct MagnetState {
    std::int8_t polarity[12] = {};
    std::uint8_t duty[12] = {};
    void set(int cube, std::uint8_t m, std::int8_t p, std::uint8_t d)
    {
        if (m < 1 || m > 12) return;
        if (p == 0) d = 0;
        if (polarity[m - 1] == p && duty[m - 1] == d) return;
        polarity[m - 1] = p;
        duty[m - 1] = d;
        recordChange(cube, m, p, d);
    }
};

struct HostCube : cube::MagnetDriver {
    explicit HostCube(int cube_id) : id(cube_id), controller(*this, static_cast<std::uint16_t>(cube_id))
    {
        controller.begin(0);
    }
    void setMagnet(std::uint8_t m, std::int8_t p, std::uint8_t d) override { state.set(id, m, p, d); }
    void allOff() override
    {
        for (std::uint8_t m = 1; m <= 12; ++m) state.set(id, m, 0, 0);
    }
    int id;
    MagnetState state;
    cube::CubeController controller;
};

// One simulated ATmega328P with its radio.
class Mcu {
public:
    explicit Mcu(const char* elf)
    {
        elf_firmware_t fw{};
        if (elf_read_firmware(elf, &fw) != 0) return;
        avr = avr_make_mcu_by_name("atmega328p");
        if (!avr) return;
        avr_init(avr);
        avr_load_firmware(avr, &fw);
        avr->frequency = 16000000;
        spi_in_ = avr_io_getirq(avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_INPUT);
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_OUTPUT), onSpiOut, this);
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 2), onCsn, this); // D10
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 1), onCe, this);  // D9
    }
    bool ok() const { return avr != nullptr; }
    // Runs until the simulated clock reaches `cycle`; false when the firmware stopped or crashed.
    bool runUntil(avr_cycle_count_t cycle)
    {
        while (avr->cycle < cycle) {
            const int s = avr_run(avr);
            if (s == cpu_Done || s == cpu_Crashed) {
                crashed = s == cpu_Crashed;
                return false;
            }
        }
        return true;
    }
    avr_t* avr = nullptr;
    chipmodels::Nrf24l01Model radio;
    bool crashed = false;

private:
    static void onSpiOut(avr_irq_t*, uint32_t v, void* p)
    {
        auto* m = static_cast<Mcu*>(p);
        avr_raise_irq(m->spi_in_, m->radio.transfer(static_cast<std::uint8_t>(v)));
    }
    static void onCsn(avr_irq_t*, uint32_t v, void* p) { static_cast<Mcu*>(p)->radio.select(v == 0); }
    static void onCe(avr_irq_t*, uint32_t v, void* p) { static_cast<Mcu*>(p)->radio.write(v != 0); }
    avr_irq_t* spi_in_ = nullptr;
};

// The real cube image: ID in EEPROM, two SX1509s on the I2C bus, magnets read off their pins.
class ImageCube {
public:
    ImageCube(const char* elf, int cube_id) : id(cube_id), mcu(elf)
    {
        expanders.attach(0x3E);
        expanders.attach(0x3F);
        if (!mcu.ok()) return;
        // EEPROM as firmware/avr/main_cube.cpp reads it: marker 0xE5, then the ID.
        std::uint8_t ee[3] = {0xE5, static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>(id >> 8)};
        avr_eeprom_desc_t d{ee, 0, 3};
        avr_ioctl(mcu.avr, AVR_IOCTL_EEPROM_SET, &d);
        twi_in_ = avr_io_getirq(mcu.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
        avr_irq_register_notify(avr_io_getirq(mcu.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), onTwi, this);
    }
    int id;
    Mcu mcu;
    chipmodels::Sx1509Bus expanders;
    MagnetState state;

private:
    void readMagnets()
    {
        for (std::uint8_t m = 1; m <= 12; ++m) {
            const chipmodels::Sx1509Model& x = *expanders.find(m <= 6 ? 0x3E : 0x3F);
            const std::uint8_t k = static_cast<std::uint8_t>((m - 1) % 6);
            const int in1 = x.output(static_cast<std::uint8_t>(2 * k)),
                      in2 = x.output(static_cast<std::uint8_t>(2 * k + 1));
            const int stby = x.output(static_cast<std::uint8_t>(12 + k / 2));
            std::int8_t p = 0;
            std::uint8_t d = 0;
            if (stby == 255 && in1 > 0 && in2 == 0)
                p = 1, d = static_cast<std::uint8_t>(in1);
            else if (stby == 255 && in2 > 0 && in1 == 0)
                p = -1, d = static_cast<std::uint8_t>(in2);
            state.set(id, m, p, d);
        }
    }
    static void onTwi(avr_irq_t*, uint32_t value, void* param)
    {
        auto* c = static_cast<ImageCube*>(param);
        avr_twi_msg_irq_t v;
        v.u.v = value;
        const std::uint8_t msg = v.u.twi.msg;
        if (msg & TWI_COND_STOP) {
            if (c->selected_) c->readMagnets();
            c->selected_ = nullptr;
        }
        if (msg & TWI_COND_START) {
            c->selected_ = c->expanders.find(static_cast<std::uint8_t>(v.u.twi.addr >> 1));
            c->first_ = true;
            if (c->selected_) avr_raise_irq(c->twi_in_, avr_twi_irq_msg(TWI_COND_ACK, v.u.twi.addr, 1));
        }
        if (!c->selected_) return;
        if (msg & TWI_COND_WRITE) {
            avr_raise_irq(c->twi_in_, avr_twi_irq_msg(TWI_COND_ACK, c->selected_->address(), 1));
            if (c->first_)
                c->reg_ = v.u.twi.data;
            else
                c->selected_->write(c->reg_++, v.u.twi.data);
            c->first_ = false;
        }
        if (msg & TWI_COND_READ)
            avr_raise_irq(c->twi_in_,
                          avr_twi_irq_msg(TWI_COND_READ, c->selected_->address(), c->selected_->read(c->reg_++)));
    }
    avr_irq_t* twi_in_ = nullptr;
    chipmodels::Sx1509Model* selected_ = nullptr;
    bool first_ = false;
    std::uint8_t reg_ = 0;
};

protocol::FrameDecoder g_host_spy, g_device_spy;
std::uint8_t g_last_state = protocol::kStateIdle;

// Bytes into the transmitter's UART: the host's frames, for the events log.
void onUartIn(avr_irq_t*, uint32_t value, void*)
{
    if (g_host_spy.push(static_cast<std::uint8_t>(value)) == protocol::FrameDecoder::kFrameReady)
        event("frame", std::string(evmc::protocol::messageTypeName(g_host_spy.frame().type)) + " seq " +
                           std::to_string(g_host_spy.frame().seq));
}

// Bytes out of it: the transmitter's answers tell its state.
void onUartOut(avr_irq_t*, uint32_t value, void*)
{
    if (g_device_spy.push(static_cast<std::uint8_t>(value)) != protocol::FrameDecoder::kFrameReady) return;
    const protocol::Frame& f = g_device_spy.frame();
    std::uint8_t state = g_last_state;
    protocol::AckPayload a{};
    protocol::StatusReport s{};
    if (f.type == protocol::kMsgAck && protocol::readAck(f.payload, f.length, &a))
        state = a.state;
    else if (f.type == protocol::kMsgStatusReport && protocol::readStatus(f.payload, f.length, &s))
        state = s.state;
    if (state != g_last_state) {
        g_last_state = state;
        event("state", protocol::stateName(state));
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
        std::fprintf(argc < 2 ? stderr : stdout, "Usage: evmc-txsim ELF [--link PATH] [--cubes N] [--cube-elf ELF] "
                                                 "[--record FILE] [--events FILE] [--duration S]\n");
        return argc < 2 ? 2 : 0;
    }
    const char* elf = argv[1];
    std::string link, record, events, cube_elf;
    int cubes = 8;
    double duration_s = 0;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "evmc-txsim: %s needs a value\n", a.c_str());
            return 2;
        }
        const char* v = argv[++i];
        if (a == "--link")
            link = v;
        else if (a == "--record")
            record = v;
        else if (a == "--events")
            events = v;
        else if (a == "--cube-elf")
            cube_elf = v;
        else if (a == "--cubes")
            cubes = std::atoi(v);
        else if (a == "--duration")
            duration_s = std::atof(v);
        else {
            std::fprintf(stderr, "evmc-txsim: unknown option '%s'\n", a.c_str());
            return 2;
        }
    }
    if (cubes < 1 || cubes > 511) {
        std::fprintf(stderr, "evmc-txsim: --cubes must be 1..511\n");
        return 2;
    }
    Mcu tx(elf);
    if (!tx.ok()) {
        std::fprintf(stderr, "evmc-txsim: cannot load %s\n", elf);
        return 2;
    }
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
    std::vector<std::unique_ptr<HostCube>> host_cubes;
    std::vector<std::unique_ptr<ImageCube>> image_cubes;
    for (int id = 1; id <= cubes; ++id) {
        if (cube_elf.empty()) {
            host_cubes.push_back(std::make_unique<HostCube>(id));
        } else {
            image_cubes.push_back(std::make_unique<ImageCube>(cube_elf.c_str(), id));
            if (!image_cubes.back()->mcu.ok()) {
                std::fprintf(stderr, "evmc-txsim: cannot load %s\n", cube_elf.c_str());
                return 2;
            }
        }
    }
    tx.radio.on_transmit = [&](const std::vector<std::uint8_t>& payload) {
        for (auto& c : host_cubes)
            if (payload.size() == protocol::kRadioPayloadBytes)
                c->controller.onRadioPayload(payload.data(), protocol::kRadioPayloadBytes, g_now_ms);
        for (auto& c : image_cubes) c->mcu.radio.receive(payload);
    };
    avr_irq_register_notify(avr_io_getirq(tx.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), onUartIn, nullptr);
    avr_irq_register_notify(avr_io_getirq(tx.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), onUartOut, nullptr);

    static uart_pty_t pty;
    uart_pty_init(tx.avr, &pty);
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
    const avr_cycle_count_t cycles_per_ms = 16000;
    bool running = true;
    bool crashed = false;
    // All MCUs advance together, one simulated millisecond at a time.
    for (std::uint32_t t = 1; running && !g_stop; ++t) {
        running = tx.runUntil(t * cycles_per_ms);
        for (auto& c : image_cubes) running = c->mcu.runUntil(t * cycles_per_ms) && running;
        crashed = tx.crashed;
        for (auto& c : image_cubes) crashed = crashed || c->mcu.crashed;
        g_now_ms = t;
        for (auto& c : host_cubes) c->controller.tick(t);
        if (duration_s > 0 && t >= duration_s * 1000) break;
        const double wall_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (t > wall_ms + 1)
            std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>((t - wall_ms) * 1000)));
    }
    if (crashed) std::fprintf(stderr, "evmc-txsim: a firmware image crashed at %u ms\n", g_now_ms);
    if (!link.empty()) ::unlink(link.c_str());
    if (g_record) std::fclose(g_record);
    if (g_events) std::fclose(g_events);
    // Not uart_pty_stop(): it joins the pty thread, which can sit in select() for good. The
    // process exit ends it.
    std::fflush(stdout);
    std::_Exit(crashed ? 3 : 0);
}
