// Tables in the command line's output whose columns line up in every language: widths are taken
// from the texts as they are printed (translated headers and names), in terminal columns (East
// Asian wide characters take two).
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace evmc::app {

int terminalWidth(const QString& text);
// `text` followed by blanks up to `width` terminal columns.
QString padToTerminalWidth(const QString& text, int width);

class TextTable {
public:
    enum class Align { Left, Right };
    TextTable(QStringList headers, std::vector<Align> align);
    void addRow(QStringList cells); // as many cells as headers
    // Every line ends with a newline; columns are separated by `gap` spaces.
    QString render(int gap = 2) const;

private:
    QStringList headers_;
    std::vector<Align> align_;
    std::vector<QStringList> rows_;
};

} // namespace evmc::app
