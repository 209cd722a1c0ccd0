// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// SIGINT, SIGTERM and SIGUSR1 ask a run to stop cleanly: finish the tournament,
// write the run file and a checkpoint, exit 0. (Slurm sends SIGTERM, or SIGUSR1
// with --signal, before it kills a job at its time limit.)

namespace strider::island {

// Installs the handlers (once); they only set a flag.
void install_stop_handlers();
// Whether a stop was asked for since the handlers were installed.
bool stop_requested();
// The number of the signal that asked, or 0.
int stop_signal();

} // namespace strider::island
