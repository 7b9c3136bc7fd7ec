#include "evmc/plots/plot_forces.h"
#include "evmc/physics/measurement_groups.h"

#include <qcustomplot.h>

#include "evmc/model/save_file.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QPageLayout>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>
#include <map>

namespace evmc::app::plots {

MeasuredSet groupMeasurements(const QVector<double>& xs, const QVector<double>& ys)
{
    MeasuredSet m;
    m.raw_x = xs;
    m.raw_y = ys;
    const physics::MeasurementGroups g =
        physics::groupByX(std::span<const double>(xs.constData(), std::size_t(xs.size())),
                          std::span<const double>(ys.constData(), std::size_t(ys.size())));
    m.x = QVector<double>(g.x.begin(), g.x.end());
    m.mean = QVector<double>(g.mean.begin(), g.mean.end());
    m.sd = QVector<double>(g.sd.begin(), g.sd.end());
    return m;
}

namespace {

const QColor kLineColors[] = {QColor(200, 30, 30), QColor(20, 90, 200), QColor(30, 150, 60), QColor(150, 60, 170),
                              QColor(220, 130, 0)};

void fillPanel(QCustomPlot& plot, QCPAxisRect* rect, const Panel& p, QCPLegend* legend)
{
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    x->setLabel(p.x_label);
    y->setLabel(p.y_label);
    if (p.log_x) {
        x->setScaleType(QCPAxis::stLogarithmic);
        x->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    if (!p.x_ticks.isEmpty()) {
        QSharedPointer<QCPAxisTickerText> ticks(new QCPAxisTickerText);
        for (double t : p.x_ticks) ticks->addTick(t, QString::number(t, 'g', 6));
        x->setTicker(ticks);
    }
    if (p.log_y) {
        y->setScaleType(QCPAxis::stLogarithmic);
        y->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    QVector<QCPGraph*> mine;
    auto add = [&](const QString& name) {
        QCPGraph* g = plot.addGraph(x, y);
        mine << g;
        g->setName(name);
        if (!name.isEmpty()) legend->addItem(new QCPPlottableLegendItem(legend, g));
        return g;
    };
    const MeasuredSet& m = p.measured;
    if (!m.x.isEmpty()) {
        QVector<double> hi, lo;
        for (int i = 0; i < m.x.size(); ++i) {
            hi << m.mean[i] + m.sd[i];
            lo << m.mean[i] - m.sd[i];
        }
        QCPGraph* low = add(QString());
        low->setData(m.x, lo, true);
        low->setPen(QPen(QColor(120, 120, 120, 90)));
        QCPGraph* high = add(QCoreApplication::translate("evmc::app::cli::Text", "measured mean +- 1 SD"));
        high->setData(m.x, hi, true);
        high->setPen(QPen(QColor(120, 120, 120, 90)));
        high->setBrush(QColor(120, 120, 120, 70));
        high->setChannelFillGraph(low);
        QCPGraph* mean = add(QString());
        mean->setData(m.x, m.mean, true);
        mean->setPen(QPen(QColor(80, 80, 80), 1, Qt::DotLine));
        QCPGraph* raw = add(QCoreApplication::translate("evmc::app::cli::Text", "measured (raw)"));
        raw->setData(m.raw_x, m.raw_y);
        raw->setLineStyle(QCPGraph::lsNone);
        raw->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(60, 60, 60), 3.5));
        raw->setPen(QPen(QColor(60, 60, 60)));
    }
    int n = 0;
    for (const Series& s : p.lines) {
        QCPGraph* g = add(s.name);
        g->setData(s.x, s.y);
        QPen pen(kLineColors[n % 5], 2);
        if (n > 0) pen.setStyle(Qt::DashLine);
        g->setPen(pen);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
        ++n;
    }
    for (int i = 0; i < mine.size(); ++i) mine[i]->rescaleAxes(i > 0);
    for (QCPAxis* a : {x, y}) {
        // Some room around the data; on log axes as a factor. A degenerate range (one point, a
        // constant series, nothing finite) gets a span of its own: QCustomPlot's tickers spin
        // on a zero or non-finite span.
        QCPRange r = a->range();
        const bool log = a->scaleType() == QCPAxis::stLogarithmic;
        if (!std::isfinite(r.lower) || !std::isfinite(r.upper) || (log && r.lower <= 0))
            r = log ? QCPRange(1e-3, 1) : QCPRange(0, 1);
        const double centre = 0.5 * (r.lower + r.upper);
        if (r.size() <= 1e-9 * std::max(1.0, std::fabs(centre))) {
            const double half = std::max(std::fabs(centre) * 0.1, 1e-9);
            r = log ? QCPRange(centre / 2, centre * 2) : QCPRange(centre - half, centre + half);
        }
        if (a == y && p.y_from_zero && !log) r = QCPRange(std::min(r.lower, 0.0), std::max(r.upper, 0.0));
        if (log)
            a->setRange(r.lower / 1.3, r.upper * 1.3);
        else
            a->setRange(r.lower - 0.05 * r.size(), r.upper + (a == y ? p.y_headroom : 0.05) * r.size());
    }
    if (p.marker_x > 0) {
        const QCPRange r = y->range();
        QCPGraph* g = add(p.marker_label);
        g->setData(QVector<double>{p.marker_x, p.marker_x}, QVector<double>{r.lower, r.upper});
        g->setPen(QPen(Qt::black, 1.5, Qt::DashDotLine));
    }
}

} // namespace

void drawPanels(QCustomPlot& plot, const QVector<Panel>& panels, int width, int height)
{
    plot.resize(width, height);
    // A widget never shown gets no resize event: the layout is set to the file's size directly, so
    // that axis coordinates map to the pixels of the saved image.
    plot.setViewport(QRect(0, 0, width, height));
    plot.setAutoAddPlottableToLegend(false); // each panel has its own legend
    plot.plotLayout()->clear();
    for (int i = 0; i < panels.size(); ++i) {
        auto* title = new QCPTextElement(&plot, panels[i].title, QFont(QStringLiteral("sans"), 10, QFont::Bold));
        plot.plotLayout()->addElement(0, i, title);
        auto* rect = new QCPAxisRect(&plot);
        plot.plotLayout()->addElement(1, i, rect);
        auto* legend = new QCPLegend;
        rect->insetLayout()->addElement(legend,
                                        Qt::AlignTop | (panels[i].legend_left ? Qt::AlignLeft : Qt::AlignRight));
        legend->setLayer(QStringLiteral("legend"));
        legend->setFont(QFont(QStringLiteral("sans"), 8));
        legend->setBrush(QColor(255, 255, 255, 210));
        fillPanel(plot, rect, panels[i], legend);
    }
    plot.plotLayout()->setRowStretchFactor(0, 0.01);
    plot.replot();
}

bool savePanels(const QString& path, const QVector<Panel>& panels, int width, int height, QString* error)
{
    QCustomPlot plot;
    drawPanels(plot, panels, width, height);
    return savePlot(plot, path, width, height, error);
}

bool encodePlot(QCustomPlot& plot, const QString& path, int width, int height, QByteArray& bytes, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    bytes.clear();
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (suffix == QLatin1String("png")) {
        if (plot.toPixmap(width, height).save(&buffer, "PNG")) return true;
    } else if (suffix == QLatin1String("pdf")) {
        // What QCustomPlot::savePdf draws, but into memory: one page of width x height points.
        QPdfWriter pdf(&buffer);
        pdf.setCreator(QStringLiteral("evmc"));
        pdf.setPageLayout(
            QPageLayout(QPageSize(QSizeF(width, height), QPageSize::Point, QString(), QPageSize::ExactMatch),
                        QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
        QCPPainter painter;
        if (painter.begin(&pdf)) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setWindow(0, 0, width, height);
            plot.toPainter(&painter, width, height);
            painter.end();
            return true;
        }
    } else {
        if (error)
            *error = QCoreApplication::translate("evmc::app::cli::Text", "plot file '%1' must end in .png or .pdf")
                         .arg(path);
        return false;
    }
    if (error) *error = QCoreApplication::translate("evmc::app::cli::Text", "cannot draw the plot '%1'").arg(path);
    return false;
}

bool savePlot(QCustomPlot& plot, const QString& path, int width, int height, QString* error)
{
    QByteArray bytes;
    if (!encodePlot(plot, path, width, height, bytes, error)) return false;
    const QString failure = saveFile(path, bytes);
    if (failure.isEmpty()) return true;
    if (error) *error = failure;
    return false;
}

} // namespace evmc::app::plots
