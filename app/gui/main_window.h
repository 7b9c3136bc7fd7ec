#pragma once

#include <QMainWindow>

namespace evmc::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
};

} // namespace evmc::app
