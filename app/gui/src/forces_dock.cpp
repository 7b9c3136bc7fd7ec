#include "evmc/gui/forces_dock.h"

#include "evmc/text/core_text.h"
#include "evmc/plots/plot_forces.h"
#include "evmc/model/save_file.h"

#include "evmc/physics/pair_geometry.h"

#include <qcustomplot.h>

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

namespace evmc::app {

namespace {

physics::ForceModelOptions airOptions()
{
    physics::ForceModelOptions o;
    o.method = physics::Method::Loops;
    o.core = physics::CoreKind::Air; // the dock applies mu(I) itself, so a new fit needs no recomputation
    return o;
}

// Gaps of the predicted curve: the paper's 0.5-20 mm.
std::vector<double> curveGaps()
{
    std::vector<double> g;
    for (int k = 0; k <= 39; ++k) g.push_back((0.5 + 0.5 * k) * 1e-3);
    return g;
}

void drawMeasured(QCustomPlot* plot, QCPAxisRect* rect, const plots::MeasuredSet& m)
{
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    if (m.x.isEmpty()) return;
    QVector<double> hi, lo;
    for (int i = 0; i < m.x.size(); ++i) {
        hi << m.mean[i] + m.sd[i];
        lo << m.mean[i] - m.sd[i];
    }
    QCPGraph* low = plot->addGraph(x, y);
    low->setData(m.x, lo, true);
    low->setPen(QPen(QColor(120, 120, 120, 90)));
    low->setName(QString());
    low->removeFromLegend();
    QCPGraph* high = plot->addGraph(x, y);
    high->setData(m.x, hi, true);
    high->setPen(QPen(QColor(120, 120, 120, 90)));
    high->setBrush(QColor(120, 120, 120, 70));
    high->setChannelFillGraph(low);
    high->setName(ForcesDock::tr("measured mean +- 1 SD"));
    QCPGraph* raw = plot->addGraph(x, y);
    raw->setData(m.raw_x, m.raw_y);
    raw->setLineStyle(QCPGraph::lsNone);
    raw->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(60, 60, 60), 3.5));
    raw->setName(ForcesDock::tr("measured (raw)"));
}

} // namespace

ForcesDock::ForcesDock(QWidget* parent) : QWidget(parent), model_(coil_, physics::Arrangement::CubeEdge, airOptions())
{
    mu_ = physics::MuModel{{coil_.mu_effective}};
    currentSpin_ = new QDoubleSpinBox(this);
    currentSpin_->setRange(0.05, 2.0);
    currentSpin_->setSingleStep(0.05);
    currentSpin_->setDecimals(2);
    currentSpin_->setSuffix(tr(" A"));
    currentSpin_->setValue(current_A_);
    gapSpin_ = new QDoubleSpinBox(this);
    gapSpin_->setRange(0.5, 20);
    gapSpin_->setSingleStep(0.5);
    gapSpin_->setDecimals(1);
    gapSpin_->setSuffix(tr(" mm"));
    gapSpin_->setValue(gap_m_ * 1e3);
    degreeSpin_ = new QSpinBox(this);
    degreeSpin_->setRange(0, 4);
    degreeSpin_->setValue(2);
    degreeSpin_->setToolTip(tr("Degree of the polynomial mu(I) = c0 + c1 I + ..."));
    loadButton_ = new QPushButton(tr("Load measured CSV..."), this);
    calibrateButton_ = new QPushButton(tr("Calibrate mu(I)"), this);
    calibrateButton_->setToolTip(tr("Least-squares fit of mu(I) to the loaded measurements"));
    pngButton_ = new QPushButton(tr("Export plot..."), this);
    csvButton_ = new QPushButton(tr("Export CSV..."), this);
    info_ = new QLabel(this);
    info_->setWordWrap(true);
    plot_ = new QCustomPlot(this);
    plot_->setMinimumHeight(220);
    plot_->plotLayout()->clear();
    gapRect_ = new QCPAxisRect(plot_);
    currentRect_ = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(0, 0, gapRect_);
    plot_->plotLayout()->addElement(0, 1, currentRect_);
    plot_->setAutoAddPlottableToLegend(true);
    plot_->legend = new QCPLegend;
    gapRect_->insetLayout()->addElement(plot_->legend, Qt::AlignTop | Qt::AlignRight);
    plot_->legend->setLayer(QStringLiteral("legend"));
    plot_->legend->setFont(QFont(font().family(), 7));
    plot_->legend->setVisible(true);
    gapRect_->axis(QCPAxis::atBottom)->setLabel(tr("gap between windings (mm)"));
    currentRect_->axis(QCPAxis::atBottom)->setLabel(tr("current (A)"));
    gapRect_->axis(QCPAxis::atLeft)->setLabel(tr("force (mN)"));
    currentRect_->axis(QCPAxis::atLeft)->setLabel(tr("force (mN)"));

    auto* form = new QFormLayout;
    // A long label (German) puts its field on the next row rather than widening the dock.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->addRow(tr("Current (force vs gap)"), currentSpin_);
    form->addRow(tr("Gap (force vs current)"), gapSpin_);
    form->addRow(tr("mu(I) degree"), degreeSpin_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(loadButton_);
    buttons->addWidget(calibrateButton_);
    auto* exports = new QHBoxLayout;
    exports->addWidget(pngButton_);
    exports->addWidget(csvButton_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addLayout(exports);
    layout->addWidget(info_);
    layout->addWidget(plot_, 1);

    connect(currentSpin_, &QDoubleSpinBox::valueChanged, this, &ForcesDock::setCurrent);
    connect(gapSpin_, &QDoubleSpinBox::valueChanged, this, &ForcesDock::setGap);
    connect(loadButton_, &QPushButton::clicked, this, &ForcesDock::openMeasurements);
    connect(calibrateButton_, &QPushButton::clicked, this, [this] {
        const QString e = calibrate();
        emit statusMessage(e.isEmpty() ? info_->text() : e);
    });
    connect(pngButton_, &QPushButton::clicked, this, &ForcesDock::exportPlotDialog);
    connect(csvButton_, &QPushButton::clicked, this, &ForcesDock::exportCsvDialog);
    redraw();
}

double ForcesDock::airForce(double gap_m)
{
    auto it = air_.find(gap_m);
    if (it == air_.end()) {
        const physics::Vec3 f = model_.airForceAt1A(gap_m);
        const physics::Vec3 dir = physics::makePair(model_.arrangement(), coil_, gap_m, 1).separationDirection();
        it = air_.emplace(gap_m, std::fabs(physics::dot(f, dir))).first;
    }
    return it->second;
}

void ForcesDock::setCurrent(double a)
{
    current_A_ = a;
    redraw();
}

void ForcesDock::setGap(double mm)
{
    gap_m_ = mm * 1e-3;
    redraw();
}

QString ForcesDock::loadMeasurements(const QString& path)
{
    const physics::MeasurementFile f = physics::loadMeasurementsCsv(path.toStdString());
    if (!f.ok()) {
        QStringList lines;
        for (const core::Diagnostic& d : f.errors) lines << translated(d);
        if (lines.isEmpty()) lines << tr("%1: no measurements").arg(path);
        info_->setText(lines.mid(0, 5).join(QLatin1Char('\n')));
        return lines.first();
    }
    for (const physics::Measurement& m : f.rows)
        if (model_.check(m.gap_m).size())
            return tr("%1, line %2: gap %3 mm cannot be computed").arg(path).arg(m.line).arg(m.gap_m * 1e3);
    rows_ = f.rows;
    measuredFile_ = path;
    // A fit belongs to the measurements it was made from: the prediction goes back to the paper's
    // constant mu until the new ones are calibrated.
    const bool hadFit = calibration_.has_value();
    calibration_.reset();
    mu_ = physics::MuModel{{coil_.mu_effective}};
    // Show the measurements where they are densest: the largest current, the gap with most currents.
    double maxI = 0;
    std::map<double, std::set<double>> currentsAtGap;
    for (const physics::Measurement& m : rows_) {
        maxI = std::max(maxI, m.current_A);
        currentsAtGap[m.gap_m].insert(m.current_A);
    }
    std::size_t best = 0;
    for (const auto& [g, cs] : currentsAtGap)
        if (cs.size() > best) best = cs.size(), gap_m_ = g;
    current_A_ = maxI;
    {
        const QSignalBlocker b1(currentSpin_), b2(gapSpin_);
        currentSpin_->setValue(current_A_);
        gapSpin_->setValue(gap_m_ * 1e3);
    }
    info_->setText(tr("%1: %n row(s)", "", static_cast<int>(rows_.size())).arg(QFileInfo(path).fileName()));
    redraw();
    if (hadFit) emit calibrationCleared();
    return {};
}

QString ForcesDock::calibrate()
{
    if (rows_.empty()) return tr("Load measurements first");
    const physics::Calibration c = physics::calibrate(
        rows_, [this](double g) { return airForce(g); }, degreeSpin_->value());
    if (c.error) return translated(*c.error);
    calibration_ = c;
    mu_ = c.mu;
    emit calibrated(mu_);
    info_->setText(
        tr("%1: %n row(s). Fitted mu(%2 A) = %3; rms residual %4 mN; R^2 = %5", "", static_cast<int>(rows_.size()))
            .arg(QFileInfo(measuredFile_).fileName())
            .arg(QLocale().toString(current_A_, 'f', 2))
            .arg(QLocale().toString(mu_.at(current_A_), 'f', 1))
            .arg(QLocale().toString(c.rms_residual_N * 1e3, 'g', 3))
            .arg(QLocale().toString(c.r_squared, 'f', 4)));
    redraw();
    return {};
}

void ForcesDock::redraw()
{
    plot_->clearGraphs();
    QCPAxis* gx = gapRect_->axis(QCPAxis::atBottom);
    QCPAxis* gy = gapRect_->axis(QCPAxis::atLeft);
    QCPAxis* cx = currentRect_->axis(QCPAxis::atBottom);
    QCPAxis* cy = currentRect_->axis(QCPAxis::atLeft);
    QVector<double> xg, yg, xi, yi;
    for (const physics::Measurement& m : rows_) {
        if (m.current_A == current_A_) xg << m.gap_m * 1e3, yg << m.force_N * 1e3;
        if (m.gap_m == gap_m_) xi << m.current_A, yi << m.force_N * 1e3;
    }
    drawMeasured(plot_, gapRect_, plots::groupMeasurements(xg, yg));
    drawMeasured(plot_, currentRect_, plots::groupMeasurements(xi, yi));
    // One legend (in the left panel) names each kind once.
    for (QCPGraph* g : currentRect_->graphs()) g->removeFromLegend();

    const QString label = calibration_ ? tr("predicted, fitted mu(I)")
                                       : tr("predicted, mu = %1").arg(QLocale().toString(mu_.at(current_A_), 'f', 0));
    QCPGraph* pg = plot_->addGraph(gx, gy);
    pg->setName(label);
    pg->setPen(QPen(QColor(200, 30, 30), 2));
    for (double g : curveGaps()) pg->addData(g * 1e3, mu_.at(current_A_) * current_A_ * current_A_ * airForce(g) * 1e3);
    QCPGraph* pc = plot_->addGraph(cx, cy);
    pc->setPen(QPen(QColor(200, 30, 30), 2));
    pc->removeFromLegend();
    const double air = airForce(gap_m_);
    for (int k = 0; k <= 48; ++k) {
        const double i = 1.2 * k / 48.0;
        pc->addData(i, mu_.at(i) * i * i * air * 1e3);
    }
    for (QCPAxisRect* r : {gapRect_, currentRect_})
        for (QCPGraph* g : r->graphs()) g->rescaleAxes(g != r->graphs().front());
    gy->setRangeLower(0);
    cy->setRangeLower(0);
    plot_->replot();
    calibrateButton_->setEnabled(!rows_.empty());
}

int ForcesDock::predictedPointCount() const
{
    int n = 0;
    for (int k = 0; k < plot_->graphCount(); ++k)
        if (plot_->graph(k)->pen().color() == QColor(200, 30, 30)) n += plot_->graph(k)->dataCount();
    return n;
}

int ForcesDock::measuredPointCount() const
{
    int n = 0;
    for (int k = 0; k < plot_->graphCount(); ++k)
        if (plot_->graph(k)->lineStyle() == QCPGraph::lsNone) n += plot_->graph(k)->dataCount();
    return n;
}

QString ForcesDock::exportPlot(const QString& path) const
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    const int w = std::max(plot_->width(), 900), h = std::max(plot_->height(), 400);
    if (suffix != QLatin1String("png") && suffix != QLatin1String("pdf"))
        return tr("%1: the file must end in .png or .pdf").arg(path);
    QString error;
    return plots::savePlot(*plot_, path, w, h, &error) ? QString() : error;
}

QString ForcesDock::exportCsv(const QString& path) const
{
    QString text = QStringLiteral("series,x,x_unit,force_N,sd_N\n");
    const double a = mu_.at(current_A_) * current_A_ * current_A_;
    for (double g : curveGaps()) {
        auto it = air_.find(g);
        if (it != air_.end())
            text +=
                QStringLiteral("predicted_vs_gap,%1,mm,%2,\n").arg(g * 1e3, 0, 'g', 6).arg(a * it->second, 0, 'g', 8);
    }
    auto it = air_.find(gap_m_);
    if (it != air_.end())
        for (int k = 0; k <= 48; ++k) {
            const double i = 1.2 * k / 48.0;
            text += QStringLiteral("predicted_vs_current,%1,A,%2,\n")
                        .arg(i, 0, 'g', 6)
                        .arg(mu_.at(i) * i * i * it->second, 0, 'g', 8);
        }
    for (const physics::Measurement& m : rows_)
        text += QStringLiteral("measured,%1,mm at %2 A,%3,\n")
                    .arg(m.gap_m * 1e3, 0, 'g', 6)
                    .arg(m.current_A, 0, 'g', 4)
                    .arg(m.force_N, 0, 'g', 8);
    return saveFile(path, text.toUtf8());
}

void ForcesDock::openMeasurements()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load measured forces"), QString(),
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (path.isEmpty()) return;
    const QString e = loadMeasurements(path);
    emit statusMessage(e.isEmpty() ? tr("Loaded %1").arg(path) : e);
}

void ForcesDock::exportPlotDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("forces.png"),
                                                      tr("PNG (*.png);;PDF (*.pdf)"));
    if (path.isEmpty()) return;
    const QString e = exportPlot(path);
    if (!e.isEmpty()) QMessageBox::warning(this, tr("Export failed"), e);
    emit statusMessage(e.isEmpty() ? tr("Wrote %1").arg(path) : e);
}

void ForcesDock::exportCsvDialog()
{
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export CSV"), QStringLiteral("forces.csv"), tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    const QString e = exportCsv(path);
    if (!e.isEmpty()) QMessageBox::warning(this, tr("Export failed"), e);
    emit statusMessage(e.isEmpty() ? tr("Wrote %1").arg(path) : e);
}

} // namespace evmc::app
