// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Every field of a record as text, doubles in hex (exact): equal texts mean equal
// records, and a failing comparison shows which field differs.

#include "deme/steady_state_deme.hpp"
#include "io/run_file.hpp"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace strider::io::test {

inline std::string hex(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%a", value);
    return buffer;
}

inline std::string text(const lgp::Program& program) {
    std::string out;
    for (const lgp::Instruction& ins : program) {
        // Appended piece by piece: GCC 12's -Wrestrict misfires on "{" + std::string.
        out += '{';
        out += std::to_string(ins.src1) + "," + std::to_string(ins.src2) + "," +
               std::to_string(ins.op) + "," + std::to_string(ins.dst);
        out += '}';
    }
    return out;
}

inline std::string text(const std::vector<double>& values) {
    std::string out;
    for (const double x : values) {
        out += hex(x) + ",";
    }
    return out;
}

inline std::string text(const control::EpisodeResult& r) {
    return "fitness=" + hex(r.fitness) + " steps=" + std::to_string(r.steps) +
           " duration_s=" + hex(r.duration_s) + " distance_m=" + hex(r.distance_m) +
           " mean_speed_mps=" + hex(r.mean_speed_mps) + " energy_j=" + hex(r.energy_j) +
           " termination=" + std::to_string(static_cast<int>(r.termination)) +
           " fell=" + std::to_string(r.fell) + " blew_up=" + std::to_string(r.blew_up) +
           " state_hash=" + std::to_string(r.state_hash) + " behaviour=" + text(r.behaviour) +
           " first_step_ahead_s=" + (r.first_step_ahead_s ? hex(*r.first_step_ahead_s) : "none") +
           " weight_over_foot_s=" + hex(r.weight_over_foot_s);
}

inline std::string text(const deme::Individual& in) {
    std::string out =
        "id=" + std::to_string(in.id) + " parents=" + std::to_string(in.parents[0]) + "," +
        std::to_string(in.parents[1]) + " birth=" + std::to_string(in.birth_tournament) +
        " origin=" + std::to_string(in.origin_deme) + " program=" + text(in.program) + " reals=";
    for (const double x : in.reals) {
        out += hex(x) + ",";
    }
    out += " arrived=";
    for (const std::uint64_t id : in.arrived_ancestors) {
        out += std::to_string(id) + ",";
    }
    return out + " " + text(in.result);
}

inline std::string text(const deme::StatsRecord& r) {
    std::string out = "t=" + std::to_string(r.tournament) + " g=" + std::to_string(r.generation) +
                      " evaluations=" + std::to_string(r.evaluations) +
                      " simulated=" + std::to_string(r.simulated) +
                      " cache_hits=" + std::to_string(r.cache_hits) +
                      " steps=" + std::to_string(r.simulated_steps) +
                      " reused=" + std::to_string(r.reused_episodes) + "/" +
                      std::to_string(r.reused_steps) + " wall=" + hex(r.wall_seconds) +
                      " best=" + hex(r.best) + " mean=" + hex(r.mean) + " median=" + hex(r.median) +
                      " std=" + hex(r.std) + " worst=" + hex(r.worst) +
                      " length=" + hex(r.mean_length) +
                      " effective=" + hex(r.mean_effective_length) + " terminations=";
    for (const std::int64_t n : r.terminations) {
        out += std::to_string(n) + ",";
    }
    return out + " blow_ups=" + std::to_string(r.blow_ups) +
           " in=" + std::to_string(r.migrants_in) + " out=" + std::to_string(r.migrants_out);
}

inline std::string text(const deme::Counters& c) {
    std::string out = "tournaments=" + std::to_string(c.tournaments) +
                      " generations=" + std::to_string(c.generations) +
                      " evaluations=" + std::to_string(c.evaluations) +
                      " simulated=" + std::to_string(c.simulated) +
                      " cache_hits=" + std::to_string(c.cache_hits) +
                      " steps=" + std::to_string(c.simulated_steps) +
                      " reused=" + std::to_string(c.reused_episodes) + "/" +
                      std::to_string(c.reused_steps) + " terminations=";
    for (const std::int64_t n : c.terminations) {
        out += std::to_string(n) + ",";
    }
    return out + " in=" + std::to_string(c.migrants_in) + " out=" + std::to_string(c.migrants_out);
}

inline std::string text(const deme::DemeState& s) {
    std::string out = "deme=" + std::to_string(s.deme_id) + " rng=";
    for (const std::uint64_t w : s.rng) {
        out += std::to_string(w) + ",";
    }
    out += " counters: " + text(s.counters) + " next_serial=" + std::to_string(s.next_serial) +
           "\nchampion: " + text(s.champion) +
           "\narchive: added=" + std::to_string(s.novelty.added);
    for (const deme::ArchivedBehaviour& b : s.novelty.behaviours) {
        out += " {" + text(b.values) + "}";
    }
    out += "\n";
    for (const deme::Individual& in : s.population) {
        out += text(in) + "\n";
    }
    return out;
}

inline std::string text(const ChampionRecord& c) {
    return "deme=" + std::to_string(c.deme) + " t=" + std::to_string(c.tournament) + " " +
           text(c.individual);
}

inline std::string text(const MigrationRecord& m) {
    return "t=" + std::to_string(m.tournament) + " " + std::to_string(m.source) + "->" +
           std::to_string(m.destination) + " id=" + std::to_string(m.id) +
           " fitness=" + hex(m.fitness) + " arrival=" + std::to_string(m.arrival_tournament) +
           " produced_best=" + std::to_string(m.produced_best);
}

template <class T>
std::string text(const std::vector<T>& records) {
    std::string out;
    for (const T& r : records) {
        out += text(r) + "\n";
    }
    return out;
}

inline std::string text(const RunContents& c) {
    const RunMetadata& m = c.metadata;
    std::string out = "schema=" + std::to_string(c.schema_version) +
                      " status=" + std::string(run_status_name(c.status)) + "\n" +
                      m.strider_version + "|" + m.git_hash + "|" + m.created + "|" +
                      m.command_line + "|" + m.config_toml + "|" + m.mode + "|" +
                      std::to_string(m.seed) + "|" + std::to_string(m.ranks) + "|" + m.ode_version +
                      "|" + m.hdf5_version + "|" + m.mpi_version + "|hosts=";
    for (const std::string& h : m.hosts) {
        out += h + ",";
    }
    out += "\n";
    for (std::size_t k = 0; k < c.stats.size(); ++k) {
        out += "deme " + std::to_string(k) + " stats:\n" + text(c.stats[k]);
    }
    for (std::size_t k = 0; k < c.champions.size(); ++k) {
        out += "deme " + std::to_string(k) + " champions:\n" + text(c.champions[k]);
    }
    out += "migrations:\n" + text(c.migrations);
    const std::pair<const char*, const std::vector<std::int64_t>*> per_deme[] = {
        {"checkpoints", &c.checkpoints},
        {"late_migrants", &c.late_migrants},
        {"rejected_messages", &c.rejected_messages}};
    for (const auto& [name, values] : per_deme) {
        out += std::string(name) + ":";
        for (const std::int64_t v : *values) {
            out += ' ';
            out += std::to_string(v);
        }
        out += "\n";
    }
    out += c.has_champion ? "champion: " + text(c.champion) + "\n" : "no champion\n";
    return out;
}

} // namespace strider::io::test
