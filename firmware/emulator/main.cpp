// evmc-txemu [--port PATH | --pty [--link PATH]] [--cubes N | --cube-ids 1,2,...] [--record FILE]
//            [--events FILE] [--watchdog-ms MS] [--radio-dies-after-ms MS] [--radio-unheard-after-ms MS]
//            [--duration S]
#include "emulator.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void usage(std::FILE* f)
{
    std::fprintf(f, "Usage: evmc-txemu (--port PATH | --pty [--link PATH]) [options]\n"
                    "Emulates the EVMC transmitter and its cubes on a pseudo-terminal, from the firmware logic.\n\n"
                    "  --port PATH              open this tty (e.g. one end of a socat pty pair)\n"
                    "  --pty                    create a pty and print its path on stdout\n"
                    "  --link PATH              with --pty: a symlink to it\n"
                    "  --cubes N                emulate cubes 1..N (default 8)\n"
                    "  --cube-ids LIST          emulate these cube IDs (comma separated)\n"
                    "  --record FILE            magnet changes as CSV: time_ms,cube,magnet,polarity,duty,slot\n"
                    "  --events FILE            host frames, state changes, watchdog trips as CSV\n"
                    "  --watchdog-ms MS         cube watchdog (default 200)\n"
                    "  --radio-dies-after-ms MS the radio chip dies after MS (its sends are unconfirmed)\n"
                    "  --radio-unheard-after-ms MS  the radio sends after MS, but no cube hears it\n"
                    "  --duration S             exit after S seconds\n"
                    "Signals: SIGUSR1 presses the trigger button, SIGUSR2 the power-down button.\n"
                    "Exit codes: 0 done, 2 bad arguments, 3 port failure.\n");
}

bool parseInt(const char* s, int lo, int hi, int* out)
{
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (!*s || *end || v < lo || v > hi) return false;
    *out = static_cast<int>(v);
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    evmc::emulator::Options o;
    int count = 8;
    bool ids_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "evmc-txemu: %s needs a value\n", name);
                std::exit(2);
            }
            return argv[++i];
        };
        auto bad = [&](const char* name, const char* v) {
            std::fprintf(stderr, "evmc-txemu: bad value '%s' for %s\n", v, name);
            std::exit(2);
        };
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else if (a == "--port")
            o.port = value("--port");
        else if (a == "--pty")
            o.create_pty = true;
        else if (a == "--link")
            o.pty_link = value("--link");
        else if (a == "--record")
            o.record_path = value("--record");
        else if (a == "--events")
            o.events_path = value("--events");
        else if (a == "--cubes") {
            const char* v = value("--cubes");
            if (!parseInt(v, 1, 511, &count)) bad("--cubes", v);
        } else if (a == "--cube-ids") {
            const char* v = value("--cube-ids");
            std::string s = v;
            std::size_t pos = 0;
            while (pos <= s.size()) {
                const std::size_t comma = s.find(',', pos);
                const std::string item = s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
                int id = 0;
                if (!parseInt(item.c_str(), 1, 511, &id)) bad("--cube-ids", v);
                o.cube_ids.push_back(id);
                if (comma == std::string::npos) break;
                pos = comma + 1;
            }
            ids_given = true;
        } else if (a == "--watchdog-ms") {
            const char* v = value("--watchdog-ms");
            if (!parseInt(v, 1, 60000, &o.watchdog_ms)) bad("--watchdog-ms", v);
        } else if (a == "--radio-dies-after-ms") {
            const char* v = value("--radio-dies-after-ms");
            if (!parseInt(v, 0, 86400000, &o.radio_dies_after_ms)) bad("--radio-dies-after-ms", v);
        } else if (a == "--radio-unheard-after-ms") {
            const char* v = value("--radio-unheard-after-ms");
            if (!parseInt(v, 0, 86400000, &o.radio_unheard_after_ms)) bad("--radio-unheard-after-ms", v);
        } else if (a == "--duration") {
            const char* v = value("--duration");
            char* end = nullptr;
            o.duration_s = std::strtod(v, &end);
            if (!*v || *end || o.duration_s <= 0) bad("--duration", v);
        } else {
            std::fprintf(stderr, "evmc-txemu: unknown option '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        }
    }
    if (o.port.empty() == !o.create_pty) {
        std::fprintf(stderr, "evmc-txemu: give exactly one of --port PATH and --pty\n");
        return 2;
    }
    if (!ids_given)
        for (int id = 1; id <= count; ++id) o.cube_ids.push_back(id);
    evmc::emulator::Emulator e(o);
    return e.run();
}
