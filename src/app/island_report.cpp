// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// Reports as Boost binary archives: the kind, the deme, then only what the kind uses.

#include "app/island_report.hpp"

#include "deme/serialization.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/array.hpp>

#include <exception>
#include <sstream>
#include <stdexcept>

namespace strider::app {
namespace {

template <class Archive>
void stats_fields(Archive& ar, deme::StatsRecord& s) {
    ar& s.tournament& s.generation& s.evaluations& s.simulated& s.cache_hits& s.simulated_steps;
    ar& s.wall_seconds;
    ar& s.best& s.mean& s.median& s.std& s.worst& s.mean_length& s.mean_effective_length;
    ar& s.terminations& s.blow_ups& s.migrants_in& s.migrants_out;
}

template <class Archive>
void migration_fields(Archive& ar, io::MigrationRecord& m) {
    ar& m.tournament& m.arrival_tournament& m.source& m.destination& m.id& m.fitness;
    deme::serialization::flag(ar, m.produced_best, "produced_best");
}

template <class Archive>
void report_fields(Archive& ar, Report& r) {
    auto kind = static_cast<std::uint8_t>(r.kind);
    ar& kind;
    if constexpr (Archive::is_loading::value) {
        if (kind < 1 || kind > 6) {
            throw std::out_of_range("report kind " + std::to_string(kind));
        }
        r.kind = static_cast<ReportKind>(kind);
    }
    ar& r.deme;
    switch (r.kind) {
    case ReportKind::stats:
        stats_fields(ar, r.stats);
        break;
    case ReportKind::champion:
        ar& r.champion.deme& r.champion.tournament& r.champion.individual;
        break;
    case ReportKind::migration:
        migration_fields(ar, r.migration);
        break;
    case ReportKind::checkpoint:
        ar& r.tournament;
        break;
    case ReportKind::stop_request:
        ar& r.signal;
        break;
    case ReportKind::finished:
        ar& r.tournament;
        deme::serialization::flag(ar, r.complete, "complete");
        deme::serialization::sequence(ar, r.ancestors);
        break;
    }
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

} // namespace strider::app
