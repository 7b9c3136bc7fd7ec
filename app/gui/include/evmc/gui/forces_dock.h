// The Forces dock: the force model's force between two side-by-side edge magnets against winding
// gap (at a chosen current) and against current (at a chosen gap), as in the paper's force figure.
// Measured forces (CSV: current_A, gap_mm, force_N, trial) are drawn as raw points, a mean +- 1 SD
// band and the predicted curve; one action fits mu(I) to them (least squares, physics/permeability.h)
// and redraws the prediction. Plots export as PNG or PDF, the curves and measurements as CSV.
#pragma once

#include "evmc/physics/force_model.h"
#include "evmc/physics/permeability.h"

#include <QWidget>

#include <map>
#include <optional>

class QCPAxisRect;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace evmc::app {

class ForcesDock : public QWidget {
    Q_OBJECT
public:
    explicit ForcesDock(QWidget* parent = nullptr);

    // Each returns an empty string when done, otherwise the reason (translated, naming the file).
    QString loadMeasurements(const QString& path);
    QString calibrate();                           // needs measurements
    QString exportPlot(const QString& path) const; // .png or .pdf
    QString exportCsv(const QString& path) const;

    bool hasMeasurements() const { return !rows_.empty(); }
    // mu(I) the prediction uses (the paper's 874 until calibrated, and again once other measurements
    // are loaded).
    const physics::MuModel& mu() const { return mu_; }
    std::optional<physics::Calibration> calibration() const { return calibration_; }
    // Plot content (tests): points of the predicted curves and of the raw measurements.
    int predictedPointCount() const;
    int measuredPointCount() const;

public slots:
    void setCurrent(double current_A); // of the force-against-gap plot
    void setGap(double gap_mm);        // of the force-against-current plot
    void openMeasurements();           // file dialog
    void exportPlotDialog();
    void exportCsvDialog();

signals:
    void statusMessage(const QString& text);
    void calibrated(const evmc::physics::MuModel& mu); // a new fit of mu(I)
    void calibrationCleared();                         // new measurements: the last fit no longer holds

private:
    double airForce(double gap_m); // air core, 1 A in both coils, magnitude (N); cached
    void redraw();

    physics::CoilSpec coil_;
    physics::ForceModel model_;
    physics::MuModel mu_;
    std::map<double, double> air_;
    std::vector<physics::Measurement> rows_;
    QString measuredFile_;
    std::optional<physics::Calibration> calibration_;
    double current_A_ = 1.2;
    double gap_m_ = 0.5e-3;

    QDoubleSpinBox* currentSpin_;
    QDoubleSpinBox* gapSpin_;
    QSpinBox* degreeSpin_;
    QPushButton *loadButton_, *calibrateButton_, *pngButton_, *csvButton_;
    QLabel* info_;
    QCustomPlot* plot_;
    QCPAxisRect* gapRect_;
    QCPAxisRect* currentRect_;
};

} // namespace evmc::app
