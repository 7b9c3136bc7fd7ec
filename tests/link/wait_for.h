// Runs the Qt event loop until `cond` holds or `timeout_ms` passes; shared by the link tests.
#pragma once

#include <QEventLoop>
#include <QObject>
#include <QTimer>

#include <functional>

namespace evmc::test {

inline bool waitFor(const std::function<bool()>& cond, int timeout_ms)
{
    if (cond()) return true;
    QEventLoop loop;
    QTimer check, deadline;
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (cond()) loop.quit();
    });
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    check.start(5);
    deadline.setSingleShot(true);
    deadline.start(timeout_ms);
    loop.exec();
    return cond();
}

} // namespace evmc::test
