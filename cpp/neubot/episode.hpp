// One call per episode: build a World from the spec, run it to the end (or to a failure status),
// record samples every sample_every seconds, return plain arrays. No Python in here.
#pragma once

#include "neubot/spec.hpp"

#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace neubot {

// Asked by the calling thread about every 50 ms of wall time while episodes run: false stops them, and
// the call throws Interrupted (the Python binding asks Python's signal handlers, so Ctrl-C works).
using KeepGoing = std::function<bool()>;

struct Interrupted : std::runtime_error {
    Interrupted() : std::runtime_error("interrupted") {}
};

// Throws std::invalid_argument for a spec outside the bounds of check_spec.hpp.
EpisodeResult run_episode(const EpisodeSpec& spec, const KeepGoing& keep_going = nullptr);

// Independent episodes on `threads` threads (each with its own ODE thread data). Results are in input
// order and identical to running each alone.
std::vector<EpisodeResult> run_episodes(const std::vector<EpisodeSpec>& specs, int threads,
                                        const KeepGoing& keep_going = nullptr);

// Pairs of modules that interpenetrate at placement (docked pairs excepted).
std::vector<std::pair<int, int>> find_overlaps(const EpisodeSpec& spec);

}  // namespace neubot
