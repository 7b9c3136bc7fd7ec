// Headless QCustomPlot figures of the force model (offscreen QApplication; see Command::needs).
// The file's extension picks the format: .png or .pdf.
#pragma once

#include <QByteArray>
#include <QString>
#include <QVector>

class QCustomPlot;

namespace evmc::app::plots {

struct Series {
    QString name;
    QVector<double> x, y;
};

// Measured rows at one axis value: the raw points and their mean +- 1 SD.
struct MeasuredSet {
    QVector<double> raw_x, raw_y; // every row (scatter)
    QVector<double> x, mean, sd;  // per distinct x (band)
};

struct Panel {
    QString title, x_label, y_label;
    MeasuredSet measured;  // may be empty
    QVector<Series> lines; // predictions (first solid, then dashed)
    bool log_x = false, log_y = false;
    double marker_x = 0;      // > 0: a dashed vertical line there...
    QString marker_label;     // ...named in the legend
    bool legend_left = false; // legend in the top-left corner (default top-right)
    QVector<double> x_ticks;  // explicit x ticks (labelled with their values), else automatic
    bool y_from_zero = false; // a linear y axis reaches down (or up) to 0, for a sense of scale
    double y_headroom = 0.05; // room above the data on a linear y axis, as a fraction of its span
};

// One or more panels side by side. Returns false with `error` set when the file cannot be written.
bool savePanels(const QString& path, const QVector<Panel>& panels, int width_px, int height_px, QString* error);
// The panels drawn into `plot` (what savePanels writes; tests look at the graphs and pixels).
void drawPanels(QCustomPlot& plot, const QVector<Panel>& panels, int width_px, int height_px);

// A plot as the bytes of a .png or .pdf file, rendered in memory so that the file can be written
// atomically (saveFile). False with `error` set for another extension of `path`.
bool encodePlot(QCustomPlot& plot, const QString& path, int width_px, int height_px, QByteArray& bytes, QString* error);
// encodePlot, then saveFile: the old file stays byte-identical when anything fails.
bool savePlot(QCustomPlot& plot, const QString& path, int width_px, int height_px, QString* error);

// Mean and sample standard deviation of ys grouped by equal xs (sorted by x).
MeasuredSet groupMeasurements(const QVector<double>& xs, const QVector<double>& ys);

} // namespace evmc::app::plots
