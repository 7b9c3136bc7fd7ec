// evmc encode CUBE MAGNET POLARITY / evmc decode VALUE
#include "evmc/cli/cli.h"

#include "evmc/protocol/command.h"

#include <QCoreApplication>

namespace evmc::app::cli {

namespace {

bool parseInt(const QString& s, long& out)
{
    bool ok = false;
    if (s.startsWith(QLatin1String("0x")) || s.startsWith(QLatin1String("0X")))
        out = s.mid(2).toLong(&ok, 16);
    else
        out = s.toLong(&ok, 10);
    return ok;
}
} // namespace

int encode(Context& ctx)
{
    if (wantsHelp(ctx)) {
        ctx.out << Text::tr("Usage: evmc encode CUBE MAGNET POLARITY") << "\n"
                << Text::tr("Prints the 16-bit signed command word for cube ID 1..511, magnet ID 1..12 and polarity "
                            "-1, 0 or +1.")
                << "\n";
        return kExitOk;
    }
    if (ctx.args.size() != 3) {
        printError(ctx, Text::tr("encode takes three arguments: CUBE MAGNET POLARITY (see 'evmc encode --help')"));
        return kExitBadInput;
    }
    long cube = 0, magnet = 0, polarity = 0;
    if (!parseInt(ctx.args[0], cube) || cube < 1 || cube > protocol::kMaxCubeId) {
        printError(ctx, Text::tr("CUBE '%1' is not a cube ID in 1..%2").arg(ctx.args[0]).arg(protocol::kMaxCubeId));
        return kExitBadInput;
    }
    if (!parseInt(ctx.args[1], magnet) || magnet < 1 || magnet > protocol::kMagnetCount) {
        printError(ctx, Text::tr("MAGNET '%1' is not a magnet ID in 1..12").arg(ctx.args[1]));
        return kExitBadInput;
    }
    QString p = ctx.args[2];
    if (p.startsWith(QLatin1Char('+'))) p = p.mid(1);
    if (!parseInt(p, polarity) || polarity < -1 || polarity > 1) {
        printError(ctx, Text::tr("POLARITY '%1' is not -1, 0 or +1").arg(ctx.args[2]));
        return kExitBadInput;
    }
    int16_t word = 0;
    protocol::encodeMagnetCommand(static_cast<uint16_t>(cube), static_cast<uint8_t>(magnet),
                                  static_cast<int8_t>(polarity), &word);
    ctx.out << word << "\t0x"
            << QString::number(static_cast<uint16_t>(word), 16).rightJustified(4, QLatin1Char('0')).toUpper() << "\n";
    return kExitOk;
}

int decode(Context& ctx)
{
    if (wantsHelp(ctx)) {
        ctx.out << Text::tr("Usage: evmc decode VALUE") << "\n"
                << Text::tr("Decodes a 16-bit command word, given as a signed decimal (-32768..32767) or as hex "
                            "(0x0000..0xFFFF).")
                << "\n";
        return kExitOk;
    }
    if (ctx.args.size() != 1) {
        printError(ctx, Text::tr("decode takes one argument: VALUE (see 'evmc decode --help')"));
        return kExitBadInput;
    }
    long v = 0;
    const bool hex = ctx.args[0].startsWith(QLatin1String("0x"), Qt::CaseInsensitive);
    if (!parseInt(ctx.args[0], v) || (hex ? (v < 0 || v > 0xFFFF) : (v < -32768 || v > 32767))) {
        printError(ctx, Text::tr("VALUE '%1' is not a 16-bit word (-32768..32767 or 0x0000..0xFFFF)").arg(ctx.args[0]));
        return kExitBadInput;
    }
    protocol::DecodedWord d;
    const auto status = protocol::decodeWord(static_cast<int16_t>(static_cast<uint16_t>(v)), &d);
    switch (status) {
    case protocol::kDecodeOk: break;
    case protocol::kDecodeBadCube:
        printError(ctx, Text::tr("invalid word: cube ID 0 in a magnet command"));
        return kExitBadInput;
    case protocol::kDecodeBadMagnet:
        printError(ctx, Text::tr("invalid word: magnet ID outside 1..12"));
        return kExitBadInput;
    case protocol::kDecodeBadPolarity:
        printError(ctx, Text::tr("invalid word: polarity code 2 is not defined"));
        return kExitBadInput;
    case protocol::kDecodeBadOpcode:
        printError(ctx, Text::tr("invalid word: unknown control opcode"));
        return kExitBadInput;
    case protocol::kDecodeReservedBits:
        printError(ctx, Text::tr("invalid word: reserved bits are set"));
        return kExitBadInput;
    }
    if (d.is_control) {
        const QString target =
            d.control.cube_id == 0 ? Text::tr("every cube") : Text::tr("cube %1").arg(d.control.cube_id);
        const QString op =
            d.control.opcode == protocol::kOpAllOff ? QStringLiteral("ALL_OFF") : QStringLiteral("KEEPALIVE");
        ctx.out << Text::tr("control %1 for %2").arg(op, target) << "\n";
    } else {
        ctx.out << Text::tr("cube %1 magnet %2 polarity %3")
                       .arg(d.magnet.cube_id)
                       .arg(d.magnet.magnet_id)
                       .arg(d.magnet.polarity > 0 ? QStringLiteral("+1") : QString::number(d.magnet.polarity))
                << "\n";
    }
    return kExitOk;
}

} // namespace evmc::app::cli
