#include "neubot/episode.hpp"

#include "neubot/check_spec.hpp"
#include "neubot/ode_runtime.hpp"
#include "neubot/world.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace neubot {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollPeriod = std::chrono::milliseconds(50);
// Reading the clock costs ~20 ns and a robot's step ~1-50 us: the clock is read every 32 steps, and every
// step once steps take over kSlowStep (a big docked cluster's take milliseconds), so that Ctrl-C and the
// budget act within a step or two whatever the scene.
constexpr long kStepsPerClockRead = 32;
constexpr auto kSlowStep = std::chrono::microseconds(500);

// Where the previous sample was taken: the contacts' mean is over the steps since.
struct LastSample {
    long steps = 0;
    long contacts = 0;
};

void record(const World& w, double surface_z, double max_thrust, LastSample& last, EpisodeResult& r) {
    r.t.push_back(w.time());
    const long steps = w.steps() - last.steps;
    r.contacts.push_back(steps > 0 ? static_cast<double>(w.contacts_made() - last.contacts) / steps : 0.0);
    last = LastSample{w.steps(), w.contacts_made()};
    double total = 0.0, com[3] = {0, 0, 0};
    for (int i = 0; i < w.n_modules(); ++i) {
        const Module& m = w.module(i);
        double p[3], q[4];
        m.pose(p, q);
        r.positions.insert(r.positions.end(), p, p + 3);
        r.quaternions.insert(r.quaternions.end(), q, q + 4);
        r.depth.push_back(m.depth(surface_z));
        for (int k = 0; k < 3; ++k) com[k] += m.mass() * p[k];
        total += m.mass();
    }
    for (double c : com) r.com.push_back(c / total);
    for (int j = 0; j < r.n_joints; ++j) {  // the spec's joints (docks add more: see the events)
        r.joint_angles.push_back(w.joint_angle(j));
        r.setpoints.push_back(w.joint_setpoint(j));
    }
    r.neural.resize(r.neural.size() + r.n_signals);
    w.signals(r.neural.data() + r.neural.size() - r.n_signals);
    const Actuators& a = w.actuators();
    for (int i = 0; i < w.n_modules(); ++i) {
        for (double x : a.thrust[i]) r.thrust.push_back(std::clamp(x, 0.0, max_thrust));
        r.polarity.insert(r.polarity.end(), a.polarity[i].begin(), a.polarity[i].end());
    }
    r.sensor_values.insert(r.sensor_values.end(), w.sensor_values().begin(), w.sensor_values().end());
}

// Runs one episode; asks keep_going (if any) every kPollPeriod of wall time and throws Interrupted when
// it says no. Polling reads no physics, so results do not depend on it.
EpisodeResult run_in_this_thread(const EpisodeSpec& spec, const KeepGoing& keep_going) {
    EpisodeResult r;
    World world(spec);
    r.n_modules = world.n_modules();
    r.n_joints = world.n_joints();
    r.n_signals = world.n_signals();
    r.n_sensors = world.n_sensors();
    const double surface = spec.settings.surface_z;
    LastSample last;

    if (!world.overlapping_modules().empty() || !world.modules_in_environment().empty()) {
        r.status = Status::stacked;
        record(world, surface, spec.settings.jet_max_thrust, last, r);
    } else {
        const double dt = spec.settings.dt;
        const long n_steps = episode_steps(spec);
        // Sample k is taken at the step nearest k * sample_every (check_spec keeps sample_every >= dt).
        auto sample_step = [&](long k) {
            const double s = static_cast<double>(k) * spec.sample_every / dt;
            return s > static_cast<double>(n_steps) + 1 ? n_steps + 1 : std::lround(s);  // no overflow
        };
        long next_sample = 0, k = 0;
        const auto start = Clock::now();
        auto last_poll = start, last_read = start;
        long stride = kStepsPerClockRead;
        const bool budget = spec.max_seconds > 0;
        const auto deadline = budget ? start + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(std::min(spec.max_seconds, 1e9)))
                                     : start;
        while (true) {
            if (world.steps() == next_sample) {
                record(world, surface, spec.settings.jet_max_thrust, last, r);
                next_sample = sample_step(++k);
            }
            if (world.steps() >= n_steps || world.status() != Status::ok) break;
            if ((keep_going || budget) && world.steps() % stride == 0) {
                const auto now = Clock::now();
                stride = now - last_read > stride * kSlowStep ? 1 : kStepsPerClockRead;
                last_read = now;
                if (budget && now > deadline) {
                    world.stop(Status::over_budget,
                               "the wall-clock budget of " + std::to_string(spec.max_seconds) + " s ran out");
                    break;  // the samples taken so far are the result
                }
                if (keep_going && now - last_poll > kPollPeriod) {
                    if (!keep_going()) throw Interrupted();
                    last_poll = now;
                }
            }
            world.step();
        }
        r.status = world.status();
    }
    r.steps = world.steps();
    r.tree_steps = world.tree_steps();
    r.lcp_errors = world.lcp_errors();
    r.events = world.events();
    return r;
}

}  // namespace

EpisodeResult run_episode(const EpisodeSpec& spec, const KeepGoing& keep_going) {
    OdeThreadScope ode;
    return run_in_this_thread(spec, keep_going);
}

std::vector<std::pair<int, int>> find_overlaps(const EpisodeSpec& spec) {
    OdeThreadScope ode;
    World world(spec);
    return world.overlapping_modules();
}

std::vector<EpisodeResult> run_episodes(const std::vector<EpisodeSpec>& specs, int threads,
                                        const KeepGoing& keep_going) {
    std::vector<EpisodeResult> results(specs.size());
    threads = std::max(1, std::min<int>(threads, static_cast<int>(specs.size())));

    // Workers take episodes in turn and stop between chunks of steps once `stop` is set; the calling
    // thread only waits and polls keep_going (Python's signal handlers run on the main thread only).
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::vector<std::exception_ptr> errors(specs.size());
    std::mutex mutex;
    std::condition_variable done_cv;
    int running = threads;
    const KeepGoing not_stopped = [&] { return !stop.load(); };
    auto worker = [&] {
        {
            OdeThreadScope ode;
            for (std::size_t i; !stop.load() && (i = next.fetch_add(1)) < specs.size();) {
                try {
                    results[i] = run_in_this_thread(specs[i], not_stopped);
                } catch (const Interrupted&) {
                } catch (...) {
                    errors[i] = std::current_exception();
                }
            }
        }
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        done_cv.notify_all();
    };
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
    {
        std::unique_lock<std::mutex> lock(mutex);
        while (!done_cv.wait_for(lock, kPollPeriod, [&] { return running == 0; }))
            if (keep_going && !stop.load()) {
                lock.unlock();
                if (!keep_going()) stop = true;
                lock.lock();
            }
    }
    for (auto& t : pool) t.join();
    if (stop) throw Interrupted();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    return results;
}

}  // namespace neubot
