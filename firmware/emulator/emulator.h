// evmc-txemu: the transmitter and N cubes emulated on the host from the firmware logic itself
// (TransmitterController, CubeController), attached to a pseudo-terminal. The radio is a perfect
// broadcast (optionally dying at a set time); each cube's magnets are recorded over time.
#pragma once

#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace evmc::emulator {

struct Options {
    std::string port;          // an existing tty (e.g. one end of a socat pty pair)
    bool create_pty = false;   // or: open a new pty and print its path
    std::string pty_link;      // with create_pty: also a symlink to the slave here
    std::vector<int> cube_ids; // the emulated cubes
    std::string record_path;   // magnet changes, CSV: time_ms,cube,magnet,polarity,duty,slot
    std::string events_path;   // host frames and state changes, CSV: time_ms,event,detail
    int watchdog_ms = evmc::cube::kDefaultWatchdogMs;
    int radio_dies_after_ms = -1;    // the radio chip dies: its sends are no longer confirmed
    int radio_unheard_after_ms = -1; // the radio sends but no cube hears it (the transmitter cannot tell)
    double duration_s = 0;           // exit after this long (0: until the port hangs up or a signal)
};

class Emulator {
public:
    explicit Emulator(Options options);
    ~Emulator();
    // Opens the port and runs until the peer hangs up, SIGTERM/SIGINT, or duration_s. SIGUSR1
    // presses the trigger button, SIGUSR2 the power-down button. Returns the exit code.
    int run();

private:
    class Recorder;
    class Radio;
    class Host;
    class Magnets;

    bool openPort();
    std::uint32_t nowMs() const;
    int runningSlot() const;
    void event(const char* what, const std::string& detail);

    Options options_;
    std::chrono::steady_clock::time_point start_;
    int fd_ = -1;
    int keep_slave_fd_ = -1; // our own pty: hold the slave so the master never hangs up
    std::FILE* events_ = nullptr;
    std::unique_ptr<Recorder> recorder_;
    std::vector<std::unique_ptr<Magnets>> magnets_;
    std::vector<std::unique_ptr<evmc::cube::CubeController>> cubes_;
    std::unique_ptr<Radio> radio_;
    std::unique_ptr<Host> host_;
    std::unique_ptr<evmc::transmitter::TransmitterController> transmitter_;
};

} // namespace evmc::emulator
