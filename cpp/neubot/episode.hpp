// One call per episode: build a World from the spec, run it to the end (or to a failure status),
// record samples every sample_every seconds, return plain arrays. No Python in here.
#pragma once

#include "neubot/spec.hpp"

#include <utility>
#include <vector>

namespace neubot {

EpisodeResult run_episode(const EpisodeSpec& spec);

// Independent episodes on `threads` threads (each with its own ODE thread data). Results are in input
// order and identical to running each alone. Robots with a trimesh shape run on one thread: Debian's ODE
// is built without thread-local collision caches, with which trimesh collision is not thread-safe.
std::vector<EpisodeResult> run_episodes(const std::vector<EpisodeSpec>& specs, int threads);

// Pairs of modules that interpenetrate at placement (docked pairs excepted).
std::vector<std::pair<int, int>> find_overlaps(const EpisodeSpec& spec);

}  // namespace neubot
