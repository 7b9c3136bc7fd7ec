// The Link dock on the offscreen platform, over an in-memory port with the transmitter logic
// behind it: connect, the script's schedule, trigger to the end, abort, power down, the log, and
// one error for an unplugged port.
#include "wait_for.h"
#include "mock_device.h"

#include "evmc/gui/link_dock.h"

#include "evmc/core/script.h"

#include <QApplication>
#include <QComboBox>
#include <QEventLoop>
#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace evmc;
using evmc::app::LinkDock;
using evmc::app::link::MockPort;
using evmc::app::link::TransmitterLink;
using evmc::test::Device;

namespace {

int argc_ = 1;
char arg0_[] = "link_dock_tests";
char* argv_[] = {arg0_, nullptr};

QApplication& qtApp()
{
    static QApplication* a = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return new QApplication(argc_, argv_);
    }();
    return *a;
}

using evmc::test::waitFor;

core::Script pivot()
{
    const auto r = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/pivot.json");
    EXPECT_TRUE(r.ok());
    return *r.script;
}

void load(app::Document& doc, const core::Script& s)
{
    app::Project p;
    p.script = s;
    p.configuration = s.initialLattice();
    doc.reset(p, QString());
}

QPushButton* button(LinkDock& d, const QString& text)
{
    for (QPushButton* b : d.findChildren<QPushButton*>())
        if (b->text() == text) return b;
    ADD_FAILURE() << "no button " << text.toStdString();
    return nullptr;
}

struct DockRig {
    DockRig()
    {
        dock.setPortFactory([this](const app::link::SerialSettings&) {
            auto p = std::make_unique<MockPort>(QStringLiteral("mock"));
            port = p.get();
            device = std::make_unique<Device>(*p);
            return p;
        });
    }
    bool app_ready = (qtApp(), true); // before any widget
    app::Document doc{nullptr};
    bool doc_ready = (load(doc, pivot()), true);
    LinkDock dock{&doc, nullptr};
    MockPort* port = nullptr;
    std::unique_ptr<Device> device;
};

} // namespace

TEST(LinkDock, ConnectsSendsTheScriptAndLogsEveryFrame)
{
    DockRig r;
    EXPECT_EQ(r.dock.schedule().entries.size(), 12u);
    QPushButton* trigger = button(r.dock, QStringLiteral("Trigger"));
    ASSERT_TRUE(trigger);
    EXPECT_FALSE(trigger->isEnabled()); // not connected yet
    r.dock.connectPort();
    ASSERT_TRUE(waitFor([&] { return r.dock.transmitterLink()->state() == TransmitterLink::State::Ready; }, 2000));
    EXPECT_TRUE(trigger->isEnabled());
    trigger->click();
    ASSERT_TRUE(waitFor(
        [&] {
            return r.device->radioed.size() == 12u &&
                   r.dock.transmitterLink()->state() == TransmitterLink::State::Ready;
        },
        4000));
    EXPECT_EQ(r.dock.errorCount(), 0) << r.dock.lastError().toStdString();
    const QString log = r.dock.logText();
    EXPECT_TRUE(log.contains(QStringLiteral("> TRIGGER seq")));
    EXPECT_TRUE(log.contains(QStringLiteral("< ACK seq")));
    EXPECT_TRUE(log.contains(QStringLiteral("schedule completed")));
    // EVMC_LINK_DOCK_PNG=path saves a picture of the dock after the run (for documentation).
    if (const QByteArray png = qgetenv("EVMC_LINK_DOCK_PNG"); !png.isEmpty()) {
        r.dock.resize(520, 760);
        EXPECT_TRUE(r.dock.grab().save(QString::fromLocal8Bit(png)));
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("link.log"));
    ASSERT_TRUE(r.dock.saveLog(path));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readAll().contains("SCHEDULE seq"));
}

TEST(LinkDock, AbortAndPowerDownSendAllOffAheadOfTheQueue)
{
    DockRig r;
    r.dock.connectPort();
    ASSERT_TRUE(waitFor([&] { return r.dock.transmitterLink()->state() == TransmitterLink::State::Ready; }, 2000));
    button(r.dock, QStringLiteral("Trigger"))->click();
    ASSERT_TRUE(waitFor([&] { return r.device->tx.state() == protocol::kStateRunning; }, 1000));
    const int offs = r.device->all_offs;
    button(r.dock, QStringLiteral("Abort"))->click();
    ASSERT_TRUE(waitFor([&] { return r.device->all_offs == offs + 1; }, 500));
    EXPECT_EQ(r.device->tx.state(), protocol::kStateIdle);
    ASSERT_TRUE(waitFor([&] { return r.dock.transmitterLink()->state() == TransmitterLink::State::Ready; }, 1000));
    button(r.dock, QStringLiteral("Power down all"))->click();
    EXPECT_TRUE(waitFor([&] { return r.device->all_offs == offs + 2; }, 500));
}

TEST(LinkDock, AnUnpluggedPortIsOneErrorAndCanBeReconnected)
{
    DockRig r;
    r.dock.connectPort();
    ASSERT_TRUE(waitFor([&] { return r.dock.transmitterLink()->state() == TransmitterLink::State::Ready; }, 2000));
    button(r.dock, QStringLiteral("Trigger"))->click();
    waitFor([] { return false; }, 200);
    r.port->unplug(QStringLiteral("mock: cable pulled"));
    waitFor([] { return false; }, 500);
    EXPECT_EQ(r.dock.errorCount(), 1);
    EXPECT_TRUE(r.dock.lastError().contains(QStringLiteral("cable pulled")));
    EXPECT_TRUE(button(r.dock, QStringLiteral("Connect"))->isEnabled());
    r.dock.connectPort();
    EXPECT_TRUE(waitFor([&] { return r.dock.transmitterLink()->state() == TransmitterLink::State::Ready; }, 2000));
}

TEST(LinkDock, SelectedManeuverOnly)
{
    qtApp();
    app::Document doc;
    const auto r = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/four-cube-demo.json");
    ASSERT_TRUE(r.ok());
    load(doc, *r.script);
    LinkDock dock(&doc);
    const size_t all = dock.schedule().entries.size();
    doc.setCurrentStep(2);
    auto* what = dock.findChildren<QComboBox*>().value(2); // port, baud, send
    ASSERT_TRUE(what);
    what->setCurrentIndex(1);
    EXPECT_LT(dock.schedule().entries.size(), all);
    EXPECT_EQ(dock.schedule().entries.front().slot, 0);
    for (const auto& c : dock.schedule().commands) EXPECT_EQ(c.step, 2);
}
