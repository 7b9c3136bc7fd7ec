// evmc render FILE --out view.png [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]
// evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] [--shape block|plate|tree]
// Both use the application's own renderer through an offscreen OpenGL 3.3 core context, so they
// need a display (an X server such as xvfb-run); main() refuses with a message when there is none.
#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/model/project.h"
#include "evmc/render/offscreen_renderer.h"

#include <QBuffer>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImageWriter>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <random>

namespace evmc::app::cli {

namespace {

bool parseSize(const QString& text, QSize& size)
{
    const QStringList parts = text.toLower().split(QLatin1Char('x'));
    if (parts.size() != 2) return false;
    bool okW = false, okH = false;
    const int w = parts[0].toInt(&okW), h = parts[1].toInt(&okH);
    if (!okW || !okH || w < 16 || h < 16 || w > 8192 || h > 8192) return false;
    size = QSize(w, h);
    return true;
}

bool parseFidelity(const QString& text, Fidelity& f)
{
    if (text == QLatin1String("proxy"))
        f = Fidelity::Proxy;
    else if (text == QLatin1String("detailed"))
        f = Fidelity::Detailed;
    else
        return false;
    return true;
}

// The benchmark's shapes. A solid block hides most of its cubes; a one-layer plate and a random
// tree (each new cube touches exactly one other, so every cube is seen) show every cube.
enum class BenchShape { Block, Plate, Tree };

core::Lattice benchLattice(BenchShape shape, int n)
{
    core::Lattice lattice;
    auto add = [&](const core::Vec3i& cell) {
        core::Cube c;
        c.id = int(lattice.size()) + 1;
        c.cell = cell;
        lattice.add(c);
    };
    if (shape == BenchShape::Block || shape == BenchShape::Plate) {
        // Filled layer by layer (row by row for the plate): connected, as a real configuration.
        const int dims = shape == BenchShape::Block ? 3 : 2;
        int side = int(std::lround(std::pow(double(n), 1.0 / dims))); // cbrt(27) may come out a hair above 3
        while ((dims == 3 ? side * side * side : side * side) < n) ++side;
        for (int i = 0; i < n; ++i)
            add(dims == 3 ? core::Vec3i{i % side, i / (side * side), (i / side) % side}
                          : core::Vec3i{i % side, 0, i / side});
        return lattice;
    }
    // A fixed seed: every run, and the baseline, draw the same tree.
    std::mt19937 random(12345);
    const core::Vec3i steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    add({0, 0, 0});
    std::vector<core::Vec3i> cells{{0, 0, 0}};
    while (int(lattice.size()) < n) {
        const core::Vec3i from = cells[std::uniform_int_distribution<std::size_t>(0, cells.size() - 1)(random)];
        const core::Vec3i cell = from + steps[std::uniform_int_distribution<int>(0, 5)(random)];
        if (cell.y < 0 || lattice.occupied(cell) || lattice.faceNeighbourCount(cell) != 1) continue;
        add(cell);
        cells.push_back(cell);
    }
    return lattice;
}

// Leftover arguments and bad values are reported the same way by both commands.
bool parse(Context& ctx, QCommandLineParser& p)
{
    p.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    if (!p.parse(QStringList{QStringLiteral("evmc")} + ctx.args)) {
        printError(ctx, p.errorText());
        return false;
    }
    return true;
}

} // namespace

int render(Context& ctx)
{
    QCommandLineParser p;
    const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("out")},
                                 Text::tr("Image file to write (PNG, JPEG, ...)."), QStringLiteral("FILE"));
    const QCommandLineOption size(QStringLiteral("size"), Text::tr("Image size, default 1024x768."),
                                  QStringLiteral("WxH"), QStringLiteral("1024x768"));
    const QCommandLineOption ids(QStringLiteral("ids"), Text::tr("Label every cube with its ID."));
    const QCommandLineOption magnets(QStringLiteral("magnets"), Text::tr("Label the magnets with their IDs."));
    const QCommandLineOption fidelity(QStringLiteral("fidelity"), Text::tr("proxy or detailed (default)."),
                                      QStringLiteral("LEVEL"), QStringLiteral("detailed"));
    p.addOptions({out, size, ids, magnets, fidelity});
    if (wantsHelp(ctx)) {
        ctx.out
            << Text::tr(
                   "Usage: evmc render FILE --out IMAGE [--size WxH] [--ids] [--magnets] [--fidelity proxy|detailed]")
            << "\n"
            << Text::tr("Renders a project, script or shape with the application's renderer (needs a display, e.g. "
                        "xvfb-run).")
            << "\n\n"
            << p.helpText().section(QLatin1Char('\n'), 2);
        return kExitOk;
    }
    if (!parse(ctx, p)) return kExitBadInput;
    if (p.positionalArguments().size() != 1) {
        printError(ctx, Text::tr("render takes one FILE (see 'evmc render --help')"));
        return kExitBadInput;
    }
    if (!p.isSet(out)) {
        printError(ctx, Text::tr("render needs --out IMAGE"));
        return kExitBadInput;
    }
    QSize pixels;
    if (!parseSize(p.value(size), pixels)) {
        printError(ctx, Text::tr("--size '%1' is not WxH with each side in 16..8192").arg(p.value(size)));
        return kExitBadInput;
    }
    Fidelity level;
    if (!parseFidelity(p.value(fidelity), level)) {
        printError(ctx, Text::tr("--fidelity '%1' is neither proxy nor detailed").arg(p.value(fidelity)));
        return kExitBadInput;
    }
    const QString file = p.positionalArguments().first();
    const ProjectLoad loaded = loadProjectOrScript(file);
    if (!loaded.ok()) {
        for (const auto& d : loaded.errors) ctx.err << translated(d) << "\n";
        printError(ctx, Text::tr("%n error(s) in %1", "", static_cast<int>(core::errorCount(loaded.errors))).arg(file));
        return kExitBadInput;
    }
    const QString target = p.value(out);
    if (!QImageWriter::supportedImageFormats().contains(QFileInfo(target).suffix().toLower().toLatin1())) {
        printError(ctx, Text::tr("cannot tell the image format of '%1' (use .png, .jpg, ...)").arg(target));
        return kExitBadInput;
    }

    OffscreenRenderer renderer;
    QString error;
    if (!renderer.create(&error)) {
        printError(ctx, error);
        return kExitFailure;
    }
    ViewState view;
    view.fidelity = level;
    const Scene scene = buildScene(loaded.project->configuration, view);
    Camera camera;
    if (auto b = loaded.project->configuration.bounds())
        camera.fit(toVector(b->first), toVector(b->second), float(pixels.width()) / float(pixels.height()));
    OverlayOptions overlay;
    overlay.cube_ids = p.isSet(ids);
    overlay.magnet_ids = p.isSet(magnets);
    overlay.occluders = &loaded.project->configuration;
    const QImage image = renderer.render(scene, camera, pixels, 4, &overlay);
    // Encoded in memory, then written atomically: a failed write leaves the old image as it was.
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, QFileInfo(target).suffix().toLower().toLatin1().constData())) {
        printError(ctx, Text::tr("cannot draw the image %1").arg(target));
        return kExitFailure;
    }
    if (!writeFile(ctx, target, bytes)) return kExitFailure;
    ctx.out << Text::tr("wrote %1 (%2x%3, %n cube(s))", "", int(loaded.project->configuration.size()))
                   .arg(target)
                   .arg(pixels.width())
                   .arg(pixels.height())
            << "\n";
    return kExitOk;
}

int benchRender(Context& ctx)
{
    QCommandLineParser p;
    const QCommandLineOption cubes(QStringLiteral("cubes"), Text::tr("Number of cubes (a solid block), default 1000."),
                                   QStringLiteral("N"), QStringLiteral("1000"));
    const QCommandLineOption fidelity(QStringLiteral("fidelity"), Text::tr("proxy or detailed (default)."),
                                      QStringLiteral("LEVEL"), QStringLiteral("detailed"));
    const QCommandLineOption frames(QStringLiteral("frames"), Text::tr("Frames to time, default 100."),
                                    QStringLiteral("K"), QStringLiteral("100"));
    const QCommandLineOption size(QStringLiteral("size"), Text::tr("Frame size, default 1280x800."),
                                  QStringLiteral("WxH"), QStringLiteral("1280x800"));
    const QCommandLineOption shapeOption(
        QStringLiteral("shape"),
        Text::tr("block (default, a solid block), plate (one layer) or tree (random, every cube seen)."),
        QStringLiteral("SHAPE"), QStringLiteral("block"));
    p.addOptions({cubes, fidelity, frames, size, shapeOption});
    if (wantsHelp(ctx)) {
        ctx.out << Text::tr("Usage: evmc bench-render --cubes N --fidelity proxy|detailed --frames K [--size WxH] "
                            "[--shape block|plate|tree]")
                << "\n"
                << Text::tr("Times the renderer on N cubes, one of them turning as in an animation, and prints "
                            "milliseconds per frame (needs a display, e.g. xvfb-run).")
                << "\n\n"
                << p.helpText().section(QLatin1Char('\n'), 2);
        return kExitOk;
    }
    if (!parse(ctx, p)) return kExitBadInput;
    bool ok = false;
    const int n = p.value(cubes).toInt(&ok);
    if (!ok || n < 1 || n > 1'000'000) {
        printError(ctx, Text::tr("--cubes '%1' is not a number in 1..1000000").arg(p.value(cubes)));
        return kExitBadInput;
    }
    const int k = p.value(frames).toInt(&ok);
    if (!ok || k < 1 || k > 100'000) {
        printError(ctx, Text::tr("--frames '%1' is not a number in 1..100000").arg(p.value(frames)));
        return kExitBadInput;
    }
    Fidelity level;
    if (!parseFidelity(p.value(fidelity), level)) {
        printError(ctx, Text::tr("--fidelity '%1' is neither proxy nor detailed").arg(p.value(fidelity)));
        return kExitBadInput;
    }
    QSize pixels;
    if (!parseSize(p.value(size), pixels)) {
        printError(ctx, Text::tr("--size '%1' is not WxH with each side in 16..8192").arg(p.value(size)));
        return kExitBadInput;
    }

    const QString shapeName = p.value(shapeOption);
    BenchShape shape;
    if (shapeName == QLatin1String("block"))
        shape = BenchShape::Block;
    else if (shapeName == QLatin1String("plate"))
        shape = BenchShape::Plate;
    else if (shapeName == QLatin1String("tree"))
        shape = BenchShape::Tree;
    else {
        printError(ctx, Text::tr("--shape '%1' is none of block, plate, tree").arg(shapeName));
        return kExitBadInput;
    }
    const core::Lattice lattice = benchLattice(shape, n);
    OffscreenRenderer renderer;
    QString error;
    if (!renderer.create(&error)) {
        printError(ctx, error);
        return kExitFailure;
    }
    Camera camera;
    if (auto b = lattice.bounds())
        camera.fit(toVector(b->first), toVector(b->second), float(pixels.width()) / float(pixels.height()));
    ViewState view;
    view.fidelity = level;
    view.moving_cube = n;
    view.selected = {1};
    // One frame untimed: shader compilation and buffer allocation are not per-frame costs.
    renderer.draw(buildScene(lattice, view), camera, pixels);
    renderer.finish();
    const core::Cube& moving = *lattice.find(n);
    QElapsedTimer timer;
    timer.start();
    // Processor time of all threads (llvmpipe renders on several) besides the wall clock: on a
    // shared machine the wall clock also counts time spent waiting for the processor.
    const std::clock_t cpuStart = std::clock();
    for (int f = 0; f < k; ++f) {
        // Every frame as in an animation: the scene rebuilt with one cube turning, drawn, finished.
        view.moving_transform.setToIdentity();
        view.moving_transform.translate(toVector(moving.cell) + QVector3D(0.5f, 0.5f, 0));
        view.moving_transform.rotate(180.0f * float(f) / float(k), 0, 0, 1);
        view.moving_transform.translate(-(toVector(moving.cell) + QVector3D(0.5f, 0.5f, 0)));
        camera.orbit(0.2f, 0);
        renderer.draw(buildScene(lattice, view), camera, pixels);
        renderer.finish();
    }
    const double ms = double(timer.nsecsElapsed()) / 1e6 / k;
    const double cpu_ms = double(std::clock() - cpuStart) * 1000.0 / CLOCKS_PER_SEC / k;
    const int drawn = int(buildScene(lattice, view).cubes.size());
    ctx.out << Text::tr(
                   "%1 cubes (%2, %3 drawn), %4, %5 frames at %6x%7 on %8: %9 ms per frame (%10 frames per second)")
                   .arg(n)
                   .arg(shapeName)
                   .arg(drawn)
                   .arg(level == Fidelity::Proxy ? QStringLiteral("proxy") : QStringLiteral("detailed"))
                   .arg(k)
                   .arg(pixels.width())
                   .arg(pixels.height())
                   .arg(renderer.glRenderer())
                   .arg(ms, 0, 'f', 2)
                   .arg(1000.0 / ms, 0, 'f', 1)
            << "\n"
            << Text::tr("processor time: %1 ms per frame (all threads)").arg(cpu_ms, 0, 'f', 2) << "\n"
            << Text::tr("%1 triangles in %2 draw calls per frame")
                   .arg(renderer.stats().triangles)
                   .arg(renderer.stats().draw_calls)
            << "\n";
    return kExitOk;
}

} // namespace evmc::app::cli
