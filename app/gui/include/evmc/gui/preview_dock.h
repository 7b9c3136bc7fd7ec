// The Preview dock: runs the physics preview (physics/preview) of the script's current maneuver or
// of the whole script, then plays it back: play, pause, scrub, real time or slow motion, with live
// plots of the hinge angle and the magnet forces. The cubes' simulated poses at the playback time
// go out through posesChanged, for the viewport to draw. The simulation runs on a worker thread;
// the dock stays responsive and a new run waits for the old one to end.
#pragma once

#include "evmc/core/script.h"
#include "evmc/physics/permeability.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

#include <QStringList>
#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QCPItemStraightLine;
class QCustomPlot;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QThread;
class QTimer;

namespace evmc::app {

class Document;

class PreviewDock : public QWidget {
    Q_OBJECT
public:
    explicit PreviewDock(QWidget* parent = nullptr);
    ~PreviewDock() override;

    // Follows the document's script and its next step (the "current maneuver").
    void attach(Document* document);
    // What Run simulates: the script and its current step (0-based).
    // Without a document (tests): the script and step to simulate.
    void setScript(const core::Script& script, int currentStep);

    void setEnvironment(preview::Environment e);
    // The force law Run uses: the paper's constant mu = 874, the physical core (saturating, nothing
    // fitted), or the calibrated mu(I) given by setCalibratedMu (the Forces dock's fit).
    enum class Law { PaperMu, Physical, Calibrated };
    void setLaw(Law law);
    Law law() const;
    void setCalibratedMu(const physics::MuModel& mu);
    // The calibration no longer holds (the Forces dock loaded other measurements): the choice goes,
    // and a run that used it falls back to the paper's mu, saying so.
    void clearCalibratedMu();
    void setWholeScript(bool whole);
    void setSpeed(double factor); // 1 = real time, 0.1 = ten times slower

    bool isRunning() const { return worker_ != nullptr; }
    bool isPlaying() const { return playing_; }
    bool hasResult() const { return result_ != nullptr; }
    const preview::RunResult* result() const { return result_.get(); }
    double playbackTime() const { return time_s_; }
    // Points in the plots (tests): hinge angle, and the force graphs' total.
    int anglePointCount() const;
    int forcePointCount() const;
    QString statusText() const;

public slots:
    void run();
    void play();
    void pause();
    void seek(double t_s);

signals:
    // Every cube's pose at the playback time (after a run, on play and on scrub).
    void posesChanged(const std::vector<evmc::preview::CubePose>& poses);
    void runFinished(bool allCaught);
    void statusMessage(const QString& text);

protected:
    void showEvent(QShowEvent* e) override;

private:
    void onWorkerDone();
    void tick();
    void showResult();
    void updateCursor();
    void updateButtons();

    const core::Script& script() const;
    int currentStep() const;
    const Document* doc_ = nullptr;
    core::Script script_; // only without a document
    int currentStep_ = 0;
    QComboBox* environment_;
    QComboBox* law_;
    physics::MuModel calibrated_;
    QComboBox* scope_;
    QComboBox* speed_;
    QPushButton *runButton_, *playButton_, *pauseButton_;
    QSlider* slider_;
    QLabel* timeLabel_;
    QLabel* status_;
    QTableWidget* results_;
    QStringList
        statusLines_; // the results as lines (statusText) // one row per maneuver: step, cube, outcome, swing and caught times
    QCustomPlot* anglePlot_;
    QCustomPlot* forcePlot_;
    QCPItemStraightLine* angleCursor_ = nullptr;
    QCPItemStraightLine* forceCursor_ = nullptr;
    QTimer* timer_;
    QThread* worker_ = nullptr;
    std::shared_ptr<preview::RunResult> pending_;
    std::shared_ptr<const preview::RunResult> result_;
    bool playing_ = false;
    double time_s_ = 0;
    double speed_factor_ = 1;
    qint64 lastTickMs_ = 0;
};

} // namespace evmc::app
