// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The stop flag and its signal handlers.

#include "island/stop_signal.hpp"

#include <csignal>
#include <initializer_list>

namespace strider::island {

namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void on_stop_signal(int signal) {
    requested = signal;
}

} // namespace

void install_stop_handlers() {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // a write in progress is not interrupted
    for (int signal : {SIGINT, SIGTERM, SIGUSR1}) {
        sigaction(signal, &action, nullptr);
    }
}

bool stop_requested() {
    return requested != 0;
}

int stop_signal() {
    return requested;
}

} // namespace strider::island
