#include "neubot/episode.hpp"

#include "neubot/ode_runtime.hpp"
#include "neubot/world.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <thread>

namespace neubot {
namespace {

void record(const World& w, double surface_z, EpisodeResult& r) {
    r.t.push_back(w.time());
    double total = 0.0, com[3] = {0, 0, 0};
    for (int i = 0; i < w.n_modules(); ++i) {
        const Module& m = w.module(i);
        const dReal* p = dBodyGetPosition(m.body());
        const dReal* q = dBodyGetQuaternion(m.body());
        r.positions.insert(r.positions.end(), p, p + 3);
        r.quaternions.insert(r.quaternions.end(), q, q + 4);
        r.depth.push_back(m.depth(surface_z));
        for (int k = 0; k < 3; ++k) com[k] += m.mass() * p[k];
        total += m.mass();
    }
    for (double c : com) r.com.push_back(c / total);
    for (int j = 0; j < w.n_joints(); ++j) {
        r.joint_angles.push_back(w.joint_angle(j));
        r.setpoints.push_back(w.joint_setpoint(j));
    }
    r.neural.resize(r.neural.size() + r.n_signals);
    w.signals(r.neural.data() + r.neural.size() - r.n_signals);
}

EpisodeResult run_in_this_thread(const EpisodeSpec& spec) {
    EpisodeResult r;
    World world(spec);
    r.n_modules = world.n_modules();
    r.n_joints = world.n_joints();
    r.n_signals = world.n_signals();
    const double surface = spec.settings.surface_z;

    if (!world.overlapping_modules().empty()) {
        r.status = "stacked";
        record(world, surface, r);
    } else {
        const double dt = spec.settings.dt;
        const long n_steps = std::lround(spec.duration / dt);
        long next_sample = 0;
        int k = 0;
        try {
            while (true) {
                if (world.steps() == next_sample) {
                    record(world, surface, r);
                    next_sample = std::lround(++k * spec.sample_every / dt);
                }
                if (world.steps() >= n_steps || world.status() != "ok") break;
                world.step();
            }
        } catch (const OdeError& e) {
            r.status = "nan";
            r.events.push_back(Event{world.time(), "ode_error", -1, e.what()});
        }
        if (r.status == "ok") r.status = world.status();
    }
    r.steps = world.steps();
    r.events.insert(r.events.begin(), world.events().begin(), world.events().end());
    return r;
}

}  // namespace

EpisodeResult run_episode(const EpisodeSpec& spec) {
    OdeThreadScope ode;
    return run_in_this_thread(spec);
}

std::vector<std::pair<int, int>> find_overlaps(const EpisodeSpec& spec) {
    OdeThreadScope ode;
    World world(spec);
    return world.overlapping_modules();
}

std::vector<EpisodeResult> run_episodes(const std::vector<EpisodeSpec>& specs, int threads) {
    std::vector<EpisodeResult> results(specs.size());
    for (const EpisodeSpec& s : specs)
        if (!s.robot.mesh.empty()) threads = 1;
    threads = std::max(1, std::min<int>(threads, static_cast<int>(specs.size())));

    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(specs.size());
    auto worker = [&] {
        OdeThreadScope ode;
        for (std::size_t i; (i = next.fetch_add(1)) < specs.size();) {
            try {
                results[i] = run_in_this_thread(specs[i]);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    if (threads == 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
    }
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    return results;
}

}  // namespace neubot
