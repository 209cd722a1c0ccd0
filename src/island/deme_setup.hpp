// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// A configuration's deme and the episodes that evaluate it: what `strider evolve`'s islands
// and `strider bench prefix-reuse` share.

#include "deme/deme_core.hpp"
#include "deme/evaluator.hpp"
#include "io/config.hpp"
#include "lgp/register_layout.hpp"

#include <memory>

namespace strider::island {

// In EvoDyn mode the 84 real genes' ranges (§3.2.3, from evodyn.max_torque and
// evodyn.rate_crossing_s) into
// config.evolution.real_genes; in ODE mode it leaves them as they are (none).
void set_real_genes(io::Config& config);

// The mode's episodes; sets the real genes (set_real_genes) as the deme needs them.
std::unique_ptr<deme::Evaluator> make_evaluator(io::Config& config);

// The deme of the config's replacement scheme: §3.1.4's steady state or §3.2.4's
// generations, deme `deme_id` of the run's seed.
std::unique_ptr<deme::DemeCore> make_deme(const io::Config& config,
                                          const lgp::RegisterLayout& layout, int deme_id,
                                          deme::Evaluator& evaluator);

} // namespace strider::island
