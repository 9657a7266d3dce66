#pragma once
// What the GUI tests share: waiting for the window's work while its event loop runs.
#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>
#include <chrono>
#include <functional>

namespace kiesel::testing {

// Runs the Qt event loop until done() holds (true) or `ms` milliseconds have passed (false):
// runs, analyses and renders report through queued signals, which only the loop delivers.
inline bool wait_for(const std::function<bool()>& done, int ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (!done()) {
        if (std::chrono::steady_clock::now() > end) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
    return true;
}

}  // namespace kiesel::testing
