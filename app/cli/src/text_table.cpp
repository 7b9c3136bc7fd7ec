#include "text_table.h"

#include <algorithm>
#include <utility>

namespace evmc::app {

namespace {

// East Asian Wide and Fullwidth code points (Unicode UAX #11), the ranges the translations use:
// Hangul Jamo, CJK punctuation to Yi, Hangul syllables, compatibility ideographs, vertical and
// fullwidth forms, and the supplementary ideographic planes.
bool wide(char32_t c)
{
    return (c >= 0x1100 && c <= 0x115F) || (c >= 0x2E80 && c <= 0x303E) || (c >= 0x3041 && c <= 0xA4CF) ||
           (c >= 0xAC00 && c <= 0xD7A3) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) ||
           (c >= 0xFF00 && c <= 0xFF60) || (c >= 0xFFE0 && c <= 0xFFE6) || (c >= 0x20000 && c <= 0x3FFFD);
}

QString padded(const QString& s, int width, TextTable::Align a)
{
    const QString fill(std::max(0, width - terminalWidth(s)), QLatin1Char(' '));
    return a == TextTable::Align::Left ? s + fill : fill + s;
}

} // namespace

int terminalWidth(const QString& text)
{
    int w = 0;
    for (const char32_t c : text.toUcs4()) w += wide(c) ? 2 : 1;
    return w;
}

QString padToTerminalWidth(const QString& text, int width) { return padded(text, width, TextTable::Align::Left); }

TextTable::TextTable(QStringList headers, std::vector<Align> align)
    : headers_(std::move(headers)), align_(std::move(align))
{
    align_.resize(static_cast<std::size_t>(headers_.size()), Align::Left);
}

void TextTable::addRow(QStringList cells)
{
    while (cells.size() < headers_.size()) cells << QString();
    rows_.push_back(std::move(cells));
}

QString TextTable::render(int gap) const
{
    const qsizetype n = headers_.size();
    std::vector<int> width(static_cast<std::size_t>(n), 0);
    for (qsizetype c = 0; c < n; ++c) {
        int& w = width[static_cast<std::size_t>(c)];
        w = terminalWidth(headers_[c]);
        for (const QStringList& r : rows_) w = std::max(w, terminalWidth(r[c]));
    }
    const QString sep(gap, QLatin1Char(' '));
    QString out;
    auto line = [&](const QStringList& cells) {
        QString l;
        for (qsizetype c = 0; c < n; ++c) {
            if (c) l += sep;
            // The last column is not padded on the right: no trailing blanks.
            const Align a = align_[static_cast<std::size_t>(c)];
            l += c + 1 == n && a == Align::Left ? cells[c] : padded(cells[c], width[static_cast<std::size_t>(c)], a);
        }
        out += l + QLatin1Char('\n');
    };
    line(headers_);
    for (const QStringList& r : rows_) line(r);
    return out;
}

} // namespace evmc::app
