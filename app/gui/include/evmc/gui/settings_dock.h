// The Settings dock: what the viewport shows (cube IDs, magnet IDs and polarities, the occupancy
// requirements of the selected maneuver), animation speed, render fidelity and language. Every
// value is kept in QSettings and comes back at the next start.
#pragma once

#include "evmc/render/cube_mesh.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace evmc::app {

class SettingsDock : public QWidget {
    Q_OBJECT
public:
    explicit SettingsDock(QWidget* parent = nullptr);

    bool showCubeIds() const;
    bool showMagnets() const;
    bool showRequirements() const;
    double animationSpeed() const;
    Fidelity fidelity() const;
    QString language() const; // "" for the system language, else a locale name ("de", "zh_CN", ...)

    // The languages offered: locale name and the language's own name.
    static QList<QPair<QString, QString>> languages();
    static QString savedLanguage(); // for main() before any window exists

public slots:
    void setAnimationSpeed(double factor);

signals:
    void showCubeIdsChanged(bool on);
    void showMagnetsChanged(bool on);
    void showRequirementsChanged(bool on);
    void animationSpeedChanged(double factor);
    void fidelityChanged(evmc::app::Fidelity f);
    void languageChanged(const QString& locale);

private:
    QCheckBox *ids_, *magnets_, *requirements_;
    QDoubleSpinBox* speed_;
    QComboBox *fidelity_, *language_;
};

} // namespace evmc::app
