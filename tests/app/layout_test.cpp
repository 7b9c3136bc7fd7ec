// At 1280x800 and 1920x1080, in every language, every dock shows its labels, buttons and boxes
// whole: none narrower than its size hint, and no dock scrolls sideways. With
// EVMC_SCREENSHOT_DIR set, it saves the window for each language and size.
#include "evmc/gui/main_window.h"
#include "evmc/gui/settings_dock.h"

#include "test_support.h"

#include <QAbstractButton>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTest>
#include <QTranslator>

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::app;

namespace {

// The widgets in `dock` cut off (narrower than their size hint), by class and text.
QStringList clipped(QDockWidget* dock)
{
    QStringList out;
    auto check = [&](QWidget* w, const QString& text) {
        if (!w->isVisibleTo(dock) || w->width() <= 0) return;
        if (w->width() + 1 < w->sizeHint().width())
            out << QStringLiteral("%1 '%2': %3 px of %4")
                       .arg(QString::fromLatin1(w->metaObject()->className()), text)
                       .arg(w->width())
                       .arg(w->sizeHint().width());
    };
    for (QLabel* l : dock->findChildren<QLabel*>())
        if (!l->wordWrap() && !l->text().isEmpty()) check(l, l->text());
    for (QAbstractButton* b : dock->findChildren<QAbstractButton*>())
        if (!b->text().isEmpty()) check(b, b->text());
    for (QComboBox* c : dock->findChildren<QComboBox*>()) check(c, c->currentText());
    if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()); scroll && scroll->horizontalScrollBar()->isVisible())
        out << QStringLiteral("a horizontal scroll bar");
    return out;
}

} // namespace

TEST(LayoutTest, NoDockCutsOffAControlInAnyLanguage)
{
    test::app();
    const QString dir = qEnvironmentVariable("EVMC_SCREENSHOT_DIR");
    QStringList failures;
    for (const auto& [code, name] : SettingsDock::languages()) {
        QTranslator translator;
        if (code != QLatin1String("en")) {
            ASSERT_TRUE(translator.load(QStringLiteral(EVMC_BINARY_DIR "/app/evmc_%1.qm").arg(code)))
                << code.toStdString();
            QCoreApplication::installTranslator(&translator);
        }
        for (const QSize size : {QSize(1280, 800), QSize(1920, 1080)}) {
            QSettings().clear(); // the first start's layout
            MainWindow window;
            window.setQuiet(true);
            window.resize(size);
            window.show();
            EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
            for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
                dock->raise();
                QTest::qWait(30);
                for (const QString& c : clipped(dock))
                    failures << QStringLiteral("%1 %2x%3 %4: %5")
                                    .arg(code)
                                    .arg(size.width())
                                    .arg(size.height())
                                    .arg(dock->objectName(), c);
                if (!dir.isEmpty())
                    window.grab().save(QStringLiteral("%1/layout-%2-%3x%4-%5.png")
                                           .arg(dir, code)
                                           .arg(size.width())
                                           .arg(size.height())
                                           .arg(dock->objectName()));
            }
        }
        QCoreApplication::removeTranslator(&translator);
    }
    EXPECT_TRUE(failures.isEmpty()) << failures.join(QLatin1Char('\n')).toStdString();
}
