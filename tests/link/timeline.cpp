#include "timeline.h"

#include <QFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace evmc::test {

std::vector<MagnetChange> expectedChanges(const app::link::LinkSchedule& s)
{
    // From core's magnet assignments and times, not from the command words: an oracle that
    // shares no code with the codec, the transmitter or the cubes under test.
    std::vector<std::pair<int, const core::TimedCommand*>> due; // slot, command
    for (const core::TimedCommand& c : s.commands)
        due.emplace_back(static_cast<int>(std::llround(c.time_s * 1000.0 / s.slot_ms)), &c);
    std::map<MagnetKey, std::pair<int, int>> state;
    std::vector<MagnetChange> out;
    std::size_t next = 0;
    // docs/protocol.md: at most 8 commands per radio payload, one payload per slot, in order.
    const int per_slot = 8;
    for (int slot = 0; next < due.size(); ++slot) {
        for (int n = 0; n < per_slot && next < due.size() && due[next].first <= slot; ++n, ++next) {
            const core::MagnetAssignment& a = due[next].second->assignment;
            const int duty = a.polarity == 0 ? 0 : std::clamp(a.duty, 0, 255);
            const MagnetKey k{a.cube_id, a.magnet_id};
            auto it = state.find(k);
            const std::pair<int, int> v{a.polarity, duty};
            if ((it == state.end() && v == std::pair<int, int>{0, 0}) || (it != state.end() && it->second == v))
                continue;
            state[k] = v;
            out.push_back({slot * s.slot_ms, k.first, k.second, v.first, v.second, slot});
        }
    }
    return out;
}

std::optional<std::vector<MagnetChange>> readRecord(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return std::nullopt;
    QTextStream in(&f);
    std::vector<MagnetChange> out;
    in.readLine(); // header
    while (!in.atEnd()) {
        const QStringList c = in.readLine().split(QLatin1Char(','));
        if (c.size() < 5) continue;
        out.push_back(
            {c[0].toInt(), c[1].toInt(), c[2].toInt(), c[3].toInt(), c[4].toInt(), c.size() > 5 ? c[5].toInt() : -1});
    }
    return out;
}

int eventTime(const QString& path, const QString& event, const QString& detail_prefix)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return -1;
    QTextStream in(&f);
    while (!in.atEnd()) {
        const QStringList c = in.readLine().split(QLatin1Char(','));
        if (c.size() >= 3 && c[1] == event && c[2].startsWith(detail_prefix)) return c[0].toInt();
    }
    return -1;
}

std::map<MagnetKey, std::vector<MagnetChange>> byMagnet(const std::vector<MagnetChange>& changes)
{
    std::map<MagnetKey, std::vector<MagnetChange>> m;
    for (const auto& c : changes) m[{c.cube, c.magnet}].push_back(c);
    return m;
}

std::map<MagnetKey, MagnetChange> stateAt(const std::vector<MagnetChange>& changes, int t_ms)
{
    std::map<MagnetKey, MagnetChange> m;
    for (const auto& c : changes)
        if (c.t_ms <= t_ms) m[{c.cube, c.magnet}] = c;
    return m;
}

} // namespace evmc::test
