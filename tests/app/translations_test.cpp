// Every translation is complete: no .ts file has an unfinished or empty entry.
#include "evmc/core/magnet_assignment.h"

#include <QDir>
#include <QFile>
#include <QTranslator>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

TEST(Translations, NoTsFileHasUnfinishedEntries)
{
    const QDir dir(QStringLiteral(EVMC_SOURCE_DIR "/translations"));
    const QStringList files = dir.entryList({QStringLiteral("*.ts")}, QDir::Files);
    for (const char* lang : {"en", "de", "fr", "ja", "zh_CN"})
        EXPECT_TRUE(files.contains(QStringLiteral("evmc_%1.ts").arg(QLatin1String(lang))))
            << "missing evmc_" << lang << ".ts";
    for (const QString& name : files) {
        QFile f(dir.filePath(name));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << name.toStdString();
        QXmlStreamReader xml(&f);
        int messages = 0;
        QString context, source;
        bool numerus = false;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement()) continue;
            if (xml.name() == QLatin1String("name"))
                context = xml.readElementText();
            else if (xml.name() == QLatin1String("message")) {
                ++messages;
                numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
            } else if (xml.name() == QLatin1String("source"))
                source = xml.readElementText();
            else if (xml.name() == QLatin1String("translation")) {
                const QString type = xml.attributes().value(QLatin1String("type")).toString();
                const QString where =
                    name + QStringLiteral(": ") + context + QStringLiteral(": \"") + source + QLatin1Char('"');
                EXPECT_NE(type, QStringLiteral("unfinished")) << where.toStdString();
                if (type == QLatin1String("vanished") || type == QLatin1String("obsolete")) continue;
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                EXPECT_FALSE(text.trimmed().isEmpty())
                    << "empty translation: " << where.toStdString() << (numerus ? " (plural)" : "");
            }
        }
        EXPECT_FALSE(xml.hasError()) << name.toStdString() << ": " << xml.errorString().toStdString();
        // English translates its plurals alone (lupdate -pluralonly).
        const bool english = name == QLatin1String("evmc_en.ts");
        EXPECT_GT(messages, english ? 10 : 100)
            << name.toStdString() << " holds almost nothing: run the update_translations target";
    }
}

TEST(Translations, EnglishPluralsHaveTheirOwnForms)
{
    QTranslator en;
    ASSERT_TRUE(en.load(QStringLiteral(EVMC_BINARY_DIR "/app/evmc_en.qm")));
    // The texts the window shows on opening a file and planning.
    EXPECT_EQ(en.translate("evmc::app::MainWindow", "Opened %1: %Ln cube(s)", nullptr, 1),
              QStringLiteral("Opened %1: %Ln cube"));
    EXPECT_EQ(en.translate("evmc::app::MainWindow", "Opened %1: %Ln cube(s)", nullptr, 4),
              QStringLiteral("Opened %1: %Ln cubes"));
    EXPECT_EQ(en.translate("evmc::app::PlanDialog", "Cancelled after %n maneuver(s): %1.", nullptr, 1),
              QStringLiteral("Cancelled after %n maneuver: %1."));
}

// The library texts lupdate cannot see are collected by translations/extract_messages.cmake; a
// semicolon in a text once split it there, and the text was never offered for translation.
TEST(Translations, LibraryTextsWithASemicolonAreTranslated)
{
    for (const char* lang : {"de", "fr", "ja", "zh_CN"}) {
        QTranslator t;
        ASSERT_TRUE(t.load(QStringLiteral(EVMC_BINARY_DIR "/app/evmc_%1.qm").arg(QLatin1String(lang)))) << lang;
        for (const char* english :
             {"the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB",
              "a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3"}) {
            const QString text = t.translate("evmc::core", english);
            EXPECT_FALSE(text.isEmpty()) << lang << ": " << english;
            EXPECT_NE(text, QString::fromLatin1(english)) << lang;
        }
    }
}

// The magnet roles are named once, by core::roleName; the window shows its translation.
TEST(Translations, MagnetRoleNamesAreCoreTexts)
{
    QTranslator de;
    ASSERT_TRUE(de.load(QStringLiteral(EVMC_BINARY_DIR "/app/evmc_de.qm")));
    EXPECT_EQ(de.translate("evmc::core", evmc::core::roleName(evmc::core::MagnetRole::Launch)),
              QStringLiteral("Start"));
    EXPECT_EQ(de.translate("evmc::core", evmc::core::roleName(evmc::core::MagnetRole::Hinge)),
              QStringLiteral("Scharnier"));
    EXPECT_EQ(de.translate("evmc::core", evmc::core::roleName(evmc::core::MagnetRole::Hold)), QStringLiteral("Halten"));
    EXPECT_EQ(de.translate("evmc::core", evmc::core::roleName(evmc::core::MagnetRole::Catch)), QStringLiteral("Fang"));
}
