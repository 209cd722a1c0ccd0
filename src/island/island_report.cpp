// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reports as Boost binary archives: the kind, the deme, then only what the kind uses.

#include "island/island_report.hpp"

#include "serialization/deme_serialization.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/array.hpp>

#include <exception>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>

namespace strider::island {
namespace {

template <class Archive>
void stats_fields(Archive& ar, deme::StatsRecord& s) {
    ar& s.tournament& s.generation& s.evaluations& s.simulated& s.cache_hits& s.simulated_steps;
    ar& s.reused_episodes& s.reused_steps;
    ar& s.wall_seconds;
    ar& s.best& s.mean& s.median& s.std& s.worst& s.mean_length& s.mean_effective_length;
    ar& s.terminations& s.blow_ups& s.migrants_in& s.migrants_out;
}

template <class Archive>
void migration_fields(Archive& ar, io::MigrationRecord& m) {
    ar& m.tournament& m.arrival_tournament& m.source& m.destination& m.id& m.fitness;
    serialization::flag(ar, m.produced_best, "produced_best");
}

template <class Archive>
void fields(Archive& ar, StatsReport& r) {
    stats_fields(ar, r.stats);
}

template <class Archive>
void fields(Archive& ar, ChampionReport& r) {
    ar& r.champion.deme& r.champion.tournament& r.champion.individual;
}

template <class Archive>
void fields(Archive& ar, MigrationReport& r) {
    migration_fields(ar, r.migration);
}

template <class Archive>
void fields(Archive& ar, CheckpointReport& r) {
    ar& r.tournament;
}

template <class Archive>
void fields(Archive& ar, StopRequestReport& r) {
    ar& r.signal;
}

template <class Archive>
void fields(Archive& ar, FinishedReport& r) {
    ar& r.tournament;
    serialization::flag(ar, r.complete, "complete");
    serialization::sequence(ar, r.ancestors);
}

using Body = decltype(Report::body);

// The body of kind `index` (the variant's index), default-constructed.
template <std::size_t... I>
Body body_of(std::size_t index, std::index_sequence<I...>) {
    Body body;
    ((index == I ? (void)body.template emplace<I>() : (void)0), ...);
    return body;
}

template <class Archive>
void report_fields(Archive& ar, Report& r) {
    auto kind = static_cast<std::uint8_t>(r.body.index() + 1);
    ar& kind;
    if constexpr (Archive::is_loading::value) {
        if (kind < 1 || kind > std::variant_size_v<Body>) {
            throw std::out_of_range("report kind " + std::to_string(kind));
        }
        r.body = body_of(kind - 1u, std::make_index_sequence<std::variant_size_v<Body>>());
    }
    ar& r.deme;
    std::visit([&](auto& body) { fields(ar, body); }, r.body);
}

} // namespace

std::string encode_report(const Report& report) {
    std::ostringstream stream(std::ios::binary);
    {
        boost::archive::binary_oarchive archive(stream);
        report_fields(archive, const_cast<Report&>(report));
    }
    return std::move(stream).str();
}

Report decode_report(std::string_view bytes) {
    Report report;
    try {
        std::istringstream stream(std::string(bytes), std::ios::binary);
        boost::archive::binary_iarchive archive(stream);
        report_fields(archive, report);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("a report between ranks did not decode: ") + e.what());
    }
    return report;
}

} // namespace strider::island
