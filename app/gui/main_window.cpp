#include "gui/main_window.h"

#include <QLabel>

namespace evmc::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("EVMC - ElectroVoxel Mission Control"));
    auto* placeholder = new QLabel(tr("No configuration loaded."), this);
    placeholder->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder);
    resize(1280, 800);
}

} // namespace evmc::app
