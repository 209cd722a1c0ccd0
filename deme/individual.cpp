// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The validation of an individual from outside: finite numbers, a known termination
// code, ordered and bounded arrived ancestors, a program valid for the layout; and the
// merging of two parents' arrived ancestors.

#include "deme/individual.hpp"

#include "lgp/errors.hpp"
#include "lgp/validate.hpp"
#include "sim/termination.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

namespace strider::deme {

std::optional<NonFinite> first_non_finite(const Individual& individual) {
    for (const auto& [name, value] : control::real_metrics(individual.result)) {
        if (!std::isfinite(value)) {
            return NonFinite{name, value};
        }
    }
    for (std::size_t i = 0; i < individual.reals.size(); ++i) {
        if (!std::isfinite(individual.reals[i])) {
            return NonFinite{"real " + std::to_string(i + 1), individual.reals[i]};
        }
    }
    if (const std::optional<double> at = individual.result.first_step_ahead_s;
        at && !std::isfinite(*at)) {
        return NonFinite{"first_step_ahead_s", *at};
    }
    const std::vector<double>& behaviour = individual.result.behaviour;
    for (std::size_t i = 0; i < behaviour.size(); ++i) {
        if (!std::isfinite(behaviour[i])) {
            return NonFinite{"behaviour value " + std::to_string(i + 1), behaviour[i]};
        }
    }
    return std::nullopt;
}

std::vector<std::uint64_t> merged_ancestors(const Individual& a, const Individual& b) {
    const std::vector<std::uint64_t>& x = a.arrived_ancestors;
    const std::vector<std::uint64_t>& y = b.arrived_ancestors;
    std::vector<std::uint64_t> out;
    out.reserve(x.size() + y.size());
    // Both strictly ascending, so the union is too: an id in both is kept once.
    std::ranges::set_union(x, y, std::back_inserter(out));
    return out;
}

std::string numbers_problem(const Individual& individual) {
    // NaN and ±Inf make every comparison and later statistic meaningless.
    if (const std::optional<NonFinite> bad = first_non_finite(individual)) {
        return bad->name + " is not finite";
    }
    // An enum from bytes can hold any code; only the listed ones mean something.
    const int termination = static_cast<int>(individual.result.termination);
    if (termination < 0 || termination >= sim::termination_count) {
        return "termination code " + std::to_string(termination) + " is not one of 0…" +
               std::to_string(sim::termination_count - 1);
    }
    // A set kept sorted is what merged_ancestors and every lookup in it rely on.
    const std::vector<std::uint64_t>& ancestors = individual.arrived_ancestors;
    if (ancestors.size() > max_arrived_ancestors) {
        return std::to_string(ancestors.size()) + " arrived ancestors, at most " +
               std::to_string(max_arrived_ancestors);
    }
    if (std::ranges::adjacent_find(ancestors, std::greater_equal<>()) != ancestors.end()) {
        return "arrived ancestors are not strictly ascending";
    }
    return {};
}

std::string individual_problem(const Individual& individual, const lgp::RegisterLayout& layout) {
    if (std::string problem = numbers_problem(individual); !problem.empty()) {
        return problem;
    }
    // A program that names registers outside the layout must never run.
    try {
        lgp::validate(individual.program, layout);
    } catch (const lgp::ProgramError& e) {
        return std::string("program: ") + e.what();
    }
    return {};
}

} // namespace strider::deme
