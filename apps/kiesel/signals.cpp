#include "signals.hpp"

#include <atomic>
#include <csignal>

#include <signal.h>

namespace kiesel::cli {

namespace {

std::atomic<int> g_stop_signal{0};
std::atomic<run::RunControl*> g_control{nullptr};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");
static_assert(std::atomic<run::RunControl*>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

extern "C" void on_stop_signal(int signal_number) {
    g_stop_signal.store(signal_number, std::memory_order_relaxed);
    if (run::RunControl* control = g_control.load(std::memory_order_relaxed)) control->request_stop();
}

void set_handler(int signal_number, void (*handler)(int), int flags) {
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = flags;
    sigaction(signal_number, &action, nullptr);
}

}  // namespace

void install_stop_handlers(run::RunControl& control) {
    g_control.store(&control, std::memory_order_relaxed);
    // SA_RESTART: a signal arriving during a write() of the results file must not make HDF5 see EINTR.
    set_handler(SIGINT, on_stop_signal, SA_RESTART | SA_RESETHAND);
    set_handler(SIGTERM, on_stop_signal, SA_RESTART | SA_RESETHAND);
}

void remove_stop_handlers() {
    set_handler(SIGINT, SIG_DFL, 0);
    set_handler(SIGTERM, SIG_DFL, 0);
    g_control.store(nullptr, std::memory_order_relaxed);
}

int stop_signal() { return g_stop_signal.load(std::memory_order_relaxed); }

void ignore_file_size_signal() { set_handler(SIGXFSZ, SIG_IGN, 0); }

}  // namespace kiesel::cli
