// A picture of the main window for the documentation, shared by the window tests.
#pragma once

#include "evmc/gui/main_window.h"
#include "evmc/gui/viewport.h"

#include <QPainter>
#include <QPixmap>

namespace evmc::test {

// The window with the viewport's own framebuffer on top (a window grab may show a stale GL
// picture under Xvfb).
inline bool saveWindowShot(app::MainWindow& window, const QString& path)
{
    QPixmap pix = window.grab();
    QPainter p(&pix);
    p.drawImage(window.viewport()->mapTo(&window, QPoint(0, 0)), window.viewport()->grabFramebuffer());
    p.end();
    return pix.save(path);
}

} // namespace evmc::test
