// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
// The cost of one migrant: encode, send, receive, decode (docs/benchmarks.md). Under
// `mpirun -np 2`, rank 0 and rank 1 pass one migrant message back and forth through
// the island model's own ByteChannel; half a round trip is one migration. With one
// rank only the codec is timed. Prints one JSON line on rank 0.
// Usage: mpirun -np 2 migration_bench [--messages N] [--length L]

#include "lgp/random.hpp"
#include "lgp/register_layout.hpp"
#include "lgp/variation.hpp"
#include "migration/byte_channel.hpp"
#include "migration/codec.hpp"
#include "migration/mpi_session.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace strider;
using Clock = std::chrono::steady_clock;

constexpr int tag = 77;

// A migrant as the quick config sends them: one individual with a 128-instruction
// program and a filled-in episode result.
deme::Individual sample_migrant(int length) {
    lgp::Rng rng(42);
    const lgp::RegisterLayout& layout = lgp::layout_by_name("ode");
    deme::Individual ind;
    ind.id = 123456;
    ind.birth_tournament = 9000;
    for (int i = 0; i < length; ++i) {
        ind.program.push_back(lgp::random_instruction(layout, rng));
    }
    ind.result.fitness = 126.765;
    ind.result.steps = 4000;
    ind.result.duration_s = 36.0;
    ind.result.distance_m = 0.5;
    ind.result.energy_j = 128.0;
    return ind;
}

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    migration::MpiSession session(argc, argv);
    int messages = 20000;
    int length = 128;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string_view flag = argv[i];
        const int value = std::atoi(argv[i + 1]);
        if ((flag != "--messages" && flag != "--length") || value < 1) {
            std::fprintf(stderr, "usage: migration_bench [--messages N>0] [--length L>0]\n");
            return 2;
        }
        (flag == "--messages" ? messages : length) = value;
    }
    int rank = 0;
    int size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const lgp::RegisterLayout& layout = lgp::layout_by_name("ode");
    const std::vector<deme::Individual> migrants{sample_migrant(length)};

    // The codec alone, in five batches; the median batch's time per message.
    std::vector<double> encode_ns;
    std::vector<double> decode_ns;
    std::string bytes;
    for (int batch = 0; batch < 5; ++batch) {
        auto start = Clock::now();
        for (int i = 0; i < messages; ++i) {
            bytes = migration::encode(migrants, 0, i);
        }
        encode_ns.push_back(seconds_since(start) * 1e9 / messages);
        start = Clock::now();
        std::size_t total = 0;
        for (int i = 0; i < messages; ++i) {
            total += migration::decode(bytes, layout, 1).migrants.size();
        }
        decode_ns.push_back(seconds_since(start) * 1e9 / messages);
        if (total != static_cast<std::size_t>(messages)) {
            std::fprintf(stderr, "migration_bench: a message lost its migrant\n");
            return 1;
        }
    }

    // Ping-pong: each half round trip encodes, sends, receives and decodes once.
    double one_way_us = -1.0;
    if (size >= 2 && rank < 2) {
        migration::ByteChannel channel(tag);
        const int peer = 1 - rank;
        std::vector<double> batches;
        const int round_trips = std::max(1, messages / 10);
        for (int batch = 0; batch < 5; ++batch) {
            MPI_Barrier(MPI_COMM_WORLD);
            const auto start = Clock::now();
            for (int i = 0; i < round_trips; ++i) {
                if (rank == 0) {
                    channel.send(peer, migration::encode(migrants, 0, i));
                    migration::decode(channel.receive(peer).bytes, layout, 1);
                } else {
                    migration::decode(channel.receive(peer).bytes, layout, 1);
                    channel.send(peer, migration::encode(migrants, 1, i));
                }
                channel.progress();
            }
            channel.finish_sends();
            batches.push_back(seconds_since(start) * 1e6 / (2.0 * round_trips));
        }
        one_way_us = median(batches);
    } else if (size >= 2) {
        for (int batch = 0; batch < 5; ++batch) {
            MPI_Barrier(MPI_COMM_WORLD);
        }
    }
    if (rank == 0) {
        std::printf("{\"ranks\": %d, \"program_length\": %d, \"message_bytes\": %zu, "
                    "\"encode_ns\": %.1f, \"decode_ns\": %.1f, \"migrant_one_way_us\": %.3f}\n",
                    size, length, bytes.size(), median(encode_ns), median(decode_ns), one_way_us);
    }
    return 0;
}
