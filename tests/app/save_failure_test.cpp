// Saves from the window that fail for real: File > Save, Script > Export Script and the Forces dock's
// CSV and plot exports onto a full and then a read-only file system (a small tmpfs; where none can
// be mounted, an injected failing device). Each must show an error dialog that names the file and
// the reason, and leave the old file byte-identical with nothing left beside it. The dialogs are
// driven from a timer inside their own event loops, so no test blocks on a modal exec().
#include "evmc/gui/forces_dock.h"
#include "evmc/gui/main_window.h"

#include "evmc/core/atomic_file.h"

#include "../core/small_file_system.h"
#include "test_support.h"

#include <QAction>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <cerrno>
#include <functional>
#include <map>

using namespace evmc;
using namespace evmc::app;

namespace {

// Answers the dialogs a save opens: a file dialog gets `file`, an error box is recorded and closed.
class DialogDriver {
public:
    explicit DialogDriver(QString file) : file_(std::move(file))
    {
        timer_.setInterval(10);
        QObject::connect(&timer_, &QTimer::timeout, [this] { poll(); });
        timer_.start();
    }

    QStringList boxes;   // "title | text" of each message box, in order
    int fileDialogs = 0; // file dialogs answered

private:
    void poll()
    {
        QWidget* modal = QApplication::activeModalWidget();
        if (auto* chooser = qobject_cast<QFileDialog*>(modal)) {
            ++fileDialogs;
            chooser->setOption(QFileDialog::DontConfirmOverwrite, true);
            chooser->selectFile(file_);
            // selectFile() leaves the name field as it is while that has the keyboard focus; in
            // session 22 the Export Script dialog on the read-only tmpfs stayed open through every
            // accept (the test hung, also at main), and closes with the name typed in as well.
            if (auto* name = chooser->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) name->setText(file_);
            static_cast<QDialog*>(chooser)->accept(); // QFileDialog::accept(), protected there
            // One that still will not take the file fails the test instead of hanging it.
            if (fileDialogs > kMostAnswers) static_cast<QDialog*>(chooser)->reject();
        } else if (auto* box = qobject_cast<QMessageBox*>(modal)) {
            boxes << box->windowTitle() + QStringLiteral(" | ") + box->text();
            box->done(QMessageBox::Ok);
        }
    }

    static constexpr int kMostAnswers = 20;
    QString file_;
    QTimer timer_;
};

QAction* actionWithShortcut(QWidget& window, const QKeySequence& key)
{
    for (QAction* a : window.findChildren<QAction*>())
        if (a->shortcut() == key) return a;
    return nullptr;
}

int g_injected_error = 0;
long failingDevice(int, const void*, unsigned long)
{
    errno = g_injected_error;
    return -1;
}

class SaveFailureTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::app();
        // The file dialogs must be Qt's own widgets for the driver to answer them.
        QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs, true);
        window_ = std::make_unique<MainWindow>();
        window_->resize(1200, 800);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        forces_ = window_->findChild<ForcesDock*>();
        ASSERT_TRUE(forces_);
        ASSERT_TRUE(fallback_.isValid());
    }
    void TearDown() override
    {
        core::setWriteFunctionForTesting(nullptr);
        window_.reset();
    }

    QString path(const char* name) const
    {
        return fs_.mounted() ? QString::fromStdString(fs_.path(name)) : fallback_.filePath(QLatin1String(name));
    }

    struct Case {
        const char* name;
        const char* file;
        std::function<void()> save; // the user's action; opens the dialogs
        int fileDialogs;            // how many file dialogs it opens
        const char* title;          // the error box's title
    };

    // Every case fails; its box names the file and `reason`, and the old bytes stay.
    void expectAllRefused(const std::vector<Case>& cases, const QString& reason,
                          const std::map<std::string, std::string>& old)
    {
        for (const Case& c : cases) {
            SCOPED_TRACE(c.name);
            DialogDriver driver(path(c.file));
            c.save();
            EXPECT_EQ(driver.fileDialogs, c.fileDialogs);
            ASSERT_EQ(driver.boxes.size(), 1) << driver.boxes.join(QStringLiteral("; ")).toStdString();
            const QString box = driver.boxes.front();
            EXPECT_TRUE(box.startsWith(QLatin1String(c.title))) << box.toStdString();
            EXPECT_TRUE(box.contains(QLatin1String(c.file) + QStringLiteral(": ") + reason)) << box.toStdString();
            EXPECT_EQ(test::readAll(path(c.file).toStdString()), old.at(c.file)) << "the old file changed";
        }
    }

    test::SmallFileSystem fs_{"4m"};
    QTemporaryDir fallback_;
    std::unique_ptr<MainWindow> window_;
    ForcesDock* forces_ = nullptr;
};

} // namespace

TEST_F(SaveFailureTest, FullAndReadOnlyDisksShowTheReasonAndKeepTheOldFiles)
{
    if (!fs_.mounted()) std::printf("no tmpfs (%s): an injected failing device instead\n", fs_.whyNotMounted().c_str());
    // The old files, written where there was room.
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/scripts/four-cube-demo.json"), false));
    ASSERT_TRUE(window_->saveTo(path("mission.evmc")));
    ASSERT_TRUE(window_->exportScriptTo(path("script.json")));
    ASSERT_EQ(forces_->exportCsv(path("forces.csv")), QString());
    ASSERT_EQ(forces_->exportPlot(path("forces.png")), QString());
    std::map<std::string, std::string> old;
    for (const char* f : {"mission.evmc", "script.json", "forces.csv", "forces.png"}) {
        old[f] = test::readAll(path(f).toStdString());
        ASSERT_FALSE(old[f].empty()) << f;
    }
    // What is saved now differs from what is on disk.
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/scripts/pivot.json"), false));
    window_->document()->setFilePath(path("mission.evmc"));

    QAction* save = actionWithShortcut(*window_, QKeySequence::Save);
    QAction* exportScript = actionWithShortcut(*window_, QKeySequence(Qt::CTRL | Qt::Key_E));
    ASSERT_TRUE(save && exportScript);
    const std::vector<Case> cases = {
        {"File > Save", "mission.evmc", [&] { save->trigger(); }, 0, "Save failed"},
        {"Script > Export Script", "script.json", [&] { exportScript->trigger(); }, 1, "Export failed"},
        {"Forces > Export CSV", "forces.csv", [&] { forces_->exportCsvDialog(); }, 1, "Export failed"},
        {"Forces > Export plot", "forces.png", [&] { forces_->exportPlotDialog(); }, 1, "Export failed"},
    };

    if (fs_.mounted()) {
        ASSERT_TRUE(fs_.fill());
    } else {
        g_injected_error = ENOSPC;
        core::setWriteFunctionForTesting(&failingDevice);
    }
    expectAllRefused(cases, QStringLiteral("cannot write the file: no space left on the device"), old);

    if (fs_.mounted()) {
        ASSERT_EQ(std::remove(fs_.path("filler").c_str()), 0);
        ASSERT_TRUE(fs_.remountReadOnly());
    } else {
        g_injected_error = EROFS;
    }
    expectAllRefused(cases, QStringLiteral("cannot write the file: the file system is read-only"), old);

    if (fs_.mounted()) {
        auto left = fs_.entries();
        std::sort(left.begin(), left.end());
        EXPECT_EQ(left, (std::vector<std::string>{"forces.csv", "forces.png", "mission.evmc", "script.json"}))
            << "a temporary file was left behind";
    }
}
