// SPDX-FileCopyrightText: 2026 Strider developers
// SPDX-License-Identifier: MIT
#pragma once
// Who sends migrants to whom: the island model's topology, as a type of its own.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strider::migration {

// A directed graph over the demes 0 … N−1. A deme is never its own neighbour. The
// demes know nothing of it: a new topology is a new subclass and a factory name.
class Topology {
public:
    // Throws std::invalid_argument when `demes` is below 1.
    explicit Topology(int demes);
    virtual ~Topology() = default;

    // The demes that `deme` sends migrants to, ascending. Throws std::out_of_range
    // for a deme outside 0 … N−1.
    std::vector<int> destinations(int deme) const;
    // The demes that send migrants to `deme`, ascending; throws as destinations().
    std::vector<int> sources(int deme) const;

    int demes() const { return demes_; }
    // The factory's name for it ("ring", "full").
    virtual std::string name() const = 0;

private:
    // Called with a deme already checked to lie in 0 … N−1.
    virtual std::vector<int> destinations_of(int deme) const = 0;
    virtual std::vector<int> sources_of(int deme) const = 0;
    void check(int deme) const;

    int demes_;
};

// The paper's ring: deme r sends to r + 1 mod N (so it hears from r − 1 mod N). One
// deme alone has no neighbour; two send to each other.
class RingTopology final : public Topology {
public:
    explicit RingTopology(int demes) : Topology(demes) {}
    std::string name() const override { return "ring"; }

private:
    std::vector<int> destinations_of(int deme) const override;
    std::vector<int> sources_of(int deme) const override;
};

// Every deme sends to every other one.
class FullyConnectedTopology final : public Topology {
public:
    explicit FullyConnectedTopology(int demes) : Topology(demes) {}
    std::string name() const override { return "full"; }

private:
    std::vector<int> destinations_of(int deme) const override;
    std::vector<int> sources_of(int deme) const override { return destinations_of(deme); }
};

// The names make_topology() knows.
inline constexpr std::array<std::string_view, 2> topology_names{"ring", "full"};

// The topology called `name` over `demes` demes. Throws std::invalid_argument for an
// unknown name (the message lists the allowed ones) or fewer than 1 deme.
std::unique_ptr<Topology> make_topology(std::string_view name, int demes);

} // namespace strider::migration
