// nrt::drive: set-up, the time loop, output, backups and replay, signals, summary, exit codes.
#include "nrt/driver.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <variant>

#include <fmt/format.h>

#include "cli.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "snapshot.hpp"

namespace nrt {
namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal kills at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr int exit_ok = 0, exit_user = 1, exit_numeric = 2, exit_signal = 130;

/// The driver's own run state (besides StateBase): output schedule and counters.
struct Schedule {
  double next_out = 0.0;
  std::int64_t out_index = 0;
  std::int64_t last_written_step = -1;
  OutputClock clock;  ///< next_out = anchor + k * interval (no accumulated rounding)
};

class Driver {
 public:
  Driver(StateBase& s, CaseHooks& h, std::string program)
      : s_(s), h_(h), program_(std::move(program)) {}
  int main(int argc, char** argv);

 private:
  int fail_user(const std::string& message, bool with_usage = false);
  int prepare();
  int restore_from(const std::string& file);
  int run_loop();
  /// One step of the schedule (dt clipping, Case::step, time advance, output when due):
  /// 0 ok, else the exit code. `replay`: no output, no backups (re-running to a failed step).
  int advance(bool replay);
  int write_output();
  int numerical_failure(std::int64_t failed_step);
  bool schedule_next_output();
  void maybe_backup(double step_seconds);
  void summary();
  /// The step count at which the run stops by steps (case end or --max-steps), -1 if none.
  std::int64_t last_step() const {
    std::int64_t last = info_.end_steps;
    if (opt_.max_steps && (last < 0 || s_.step + *opt_.max_steps < last))
      last = s_.step + *opt_.max_steps;
    return last;
  }
  void print_profile(double wall) const;

  StateBase& s_;
  CaseHooks& h_;
  std::string program_;
  cli::Options opt_;
  RunInfo info_;
  Output out_;
  Schedule sched_, backup_sched_;
  Backup backup_;
  std::optional<progress::Reporter> rep_;
  double end_time_ = 0.0;
  double t_start_ = 0.0, particle_steps_ = 0.0;
  std::int64_t step_start_ = 0;
  Clock::time_point wall_start_, program_start_ = Clock::now();
  double backup_cost_ = 0.0, since_backup_ = 0.0;
  bool restarted_ = false;
  bool in_step_ = false;  ///< Case::step is running (a failure then leaves a half-updated state)
};

int Driver::fail_user(const std::string& message, bool with_usage) {
  if (rep_) rep_->clear();
  std::fprintf(stderr, "%s: error: %s\n", program_.c_str(), message.c_str());
  if (with_usage) std::fprintf(stderr, "%s", cli::usage(program_, s_.params).c_str());
  return exit_user;
}

int Driver::main(int argc, char** argv) {
  install_signal_handlers();  // a signal during set-up stops the run before its first step
  const std::string err = cli::parse(argc, argv, opt_);
  for (const auto& [name, value] : opt_.sets) s_.overrides.push_back({name, value, false});
  h_.init();
  if (opt_.help) {
    std::printf("%s", cli::usage(program_, s_.params).c_str());
    return exit_ok;
  }
  if (!err.empty()) return fail_user(err, true);
  for (const auto& o : s_.overrides)
    if (!o.used) {
      std::string known;
      for (const auto& p : s_.params) known += (known.empty() ? "" : ", ") + p.name;
      return fail_user(fmt::format("--set {}: no param of that name (params: {})", o.name,
                                   known.empty() ? "none" : known));
    }
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
  s_.profiling = std::getenv("NRT_PROFILE") != nullptr;
  if (int rc = prepare(); rc != exit_ok) return rc;
  return run_loop();
}

int Driver::restore_from(const std::string& file) {
  auto got = io::read_snapshot(file);
  if (auto* e = std::get_if<io::Error>(&got)) return fail_user("--restart: " + e->message);
  const io::Snapshot& snap = std::get<io::Snapshot>(got);
  if (std::string e = restore_state(s_, snap); !e.empty())
    return fail_user(fmt::format("--restart {}: {}", file, e));
  auto state = [&](const char* name, double fallback) {
    const io::Global* g = snap.find_state(name);
    return g ? g->value[0] : fallback;
  };
  sched_.next_out = state("next_output", s_.t);
  if (snap.find_state("output_count"))
    sched_.clock.restore({state("output_anchor", 0.0), state("output_interval", 0.0),
                          static_cast<std::int64_t>(state("output_count", 0.0))});
  sched_.out_index = snap.output_index + 1;
  sched_.last_written_step = s_.step;
  s_.next_id = static_cast<std::int64_t>(state("next_id", static_cast<double>(s_.n)));
  s_.removed = static_cast<std::int64_t>(state("removed", 0.0));
  s_.seed = static_cast<std::uint64_t>(state("seed_lo", 0.0)) |
            static_cast<std::uint64_t>(state("seed_hi", 0.0)) << 32;
  restarted_ = true;
  return exit_ok;
}

int Driver::prepare() {
  if (opt_.restart)
    if (int rc = restore_from(*opt_.restart); rc != exit_ok) return rc;
  info_ = h_.setup();
  if (s_.has_error()) return fail_user(s_.error());
  if (opt_.seed)
    s_.seed = *opt_.seed;
  else if (!restarted_)
    s_.seed = info_.seed;
  end_time_ = opt_.end_time ? *opt_.end_time : info_.end_time;
  if (!restarted_) {
    h_.create();
    if (s_.has_error()) return fail_user(s_.error());
  }
  const Format format = opt_.format ? *opt_.format : info_.format;
  const std::string dir = opt_.out ? *opt_.out : info_.name + "_out";
  if (auto e = out_.open(format, dir, info_.name, restarted_, sched_.out_index))
    return fail_user(e->message);
  rep_.emplace(isatty(2) != 0, opt_.quiet);
  rep_->start(s_.t, s_.step, end_time_, last_step());
  if (!s_.check_all_finite("the initial values")) return numerical_failure(-1);
  if (!restarted_) {
    const bool scheduled = schedule_next_output();
    if (int rc = write_output(); rc != exit_ok) return rc;
    if (!scheduled) return numerical_failure(-1);
  }
  return exit_ok;
}

bool Driver::schedule_next_output() {
  const double dt_out = h_.output_interval();
  if (dt_out > 0.0 && !std::isnan(dt_out)) {
    sched_.next_out = sched_.clock.next(s_.t, dt_out);
    // An output that rounding puts a hair before the end time is the end-time output.
    if (std::abs(end_time_ - sched_.next_out) <= 1e-9 * dt_out) sched_.next_out = end_time_;
    return true;
  }
  if (!s_.has_error())
    s_.setup_error(
        fmt::format("the output interval is {} at t = {} (it must be positive)", dt_out, s_.t));
  return false;
}

int Driver::write_output() {
  if (!out_.enabled()) {
    sched_.last_written_step = s_.step;
    return exit_ok;
  }
  io::SnapshotView v;
  fill_view(s_, v);
  v.case_name = info_.name;
  v.time = s_.t;
  v.step = s_.step;
  v.output_index = sched_.out_index;
  auto add = [&](const char* name, double x) {
    io::Global g;
    g.name = name;
    g.value[0] = x;
    v.state.push_back(g);
  };
  add("next_output", sched_.next_out);
  const OutputClock::State clock = sched_.clock.state();
  add("output_anchor", clock.anchor);
  add("output_interval", clock.interval);
  add("output_count", static_cast<double>(clock.count));
  add("next_id", static_cast<double>(s_.next_id));
  add("removed", static_cast<double>(s_.removed));
  add("seed_lo", static_cast<double>(s_.seed & 0xffffffffULL));
  add("seed_hi", static_cast<double>(s_.seed >> 32));
  std::string file;
  const double t0 = wall_seconds();
  if (auto e = out_.write(v, file)) return fail_user(e->message);
  s_.profile.output += wall_seconds() - t0;
  ++s_.profile.outputs;
  if (rep_) rep_->output(s_.t, s_.step, particle_steps_, file);
  ++sched_.out_index;
  sched_.last_written_step = s_.step;
  return exit_ok;
}

int Driver::advance(bool replay) {
  const double user_dt = *s_.user_dt;
  if (!(user_dt > 0.0) || !std::isfinite(user_dt)) {
    s_.setup_error(fmt::format("dt = {} at step {}, t = {} (dt must be positive and finite)",
                               user_dt, s_.step, s_.t));
    return exit_numeric;
  }
  const double target = std::min(sched_.next_out, end_time_);
  double dt = user_dt;
  bool hit = false;
  if (s_.t + user_dt >= target - 1e-9 * user_dt) {
    dt = target - s_.t;
    hit = true;
  }
  s_.dt = dt;
  const int n_before = s_.n;
  in_step_ = true;
  if (h_.step() != Status::ok) return exit_numeric;
  in_step_ = false;
  s_.t = hit ? target : s_.t + dt;
  ++s_.step;
  if (!replay) particle_steps_ += n_before;
  if (hit && s_.t == sched_.next_out) {
    // The next output time is part of the written state (a restart continues the schedule).
    const bool scheduled = schedule_next_output();
    if (!replay)
      if (int rc = write_output(); rc != exit_ok) return rc;
    if (!scheduled) return exit_numeric;
  }
  return exit_ok;
}

void Driver::maybe_backup(double step_seconds) {
  since_backup_ += step_seconds;
  // Backups cost at most ~1% of the stepping time; a failure replays at most ~100 backup costs.
  if (since_backup_ < 100.0 * backup_cost_) return;
  const auto t0 = Clock::now();
  backup_.save(s_);
  backup_sched_ = sched_;
  backup_cost_ = seconds_since(t0);
  since_backup_ = 0.0;
  s_.profile.backup += backup_cost_;
  ++s_.profile.backups;
}

int Driver::run_loop() {
  t_start_ = s_.t;
  step_start_ = s_.step;
  wall_start_ = Clock::now();
  rep_->start(s_.t, s_.step, end_time_, last_step());
  backup_cost_ = 0.0;
  maybe_backup(0.0);
  int rc = exit_ok;
  while (rc == exit_ok) {
    if (s_.t >= end_time_) break;
    if (info_.end_steps >= 0 && s_.step >= info_.end_steps) break;
    if (opt_.max_steps && s_.step - step_start_ >= *opt_.max_steps) break;
    if (g_signal != 0) break;
    const std::int64_t k = s_.step;
    const auto t0 = Clock::now();
    rc = advance(false);
    if (rc == exit_numeric) return numerical_failure(k);
    if (rc != exit_ok) return rc;
    maybe_backup(seconds_since(t0));
    rep_->step(s_.t, s_.step, particle_steps_);
  }
  if (sched_.last_written_step != s_.step)
    if (int w = write_output(); w != exit_ok) return w;
  rep_->clear();
  if (g_signal != 0)
    std::fprintf(stderr, "%s: interrupted by signal %d at step %lld, t = %.17g%s\n",
                 program_.c_str(), static_cast<int>(g_signal), static_cast<long long>(s_.step),
                 s_.t,
                 out_.enabled() ? fmt::format("; state written to {}", out_.last()).c_str() : "");
  summary();
  return g_signal != 0 ? exit_signal : exit_ok;
}

/// A step failed (or dt/the output interval was invalid) at step `failed_step` (-1: at set-up):
/// bring back the state at the start of that step (backup + deterministic replay), write it.
int Driver::numerical_failure(std::int64_t failed_step) {
  const std::string message = s_.error();
  if (in_step_) {
    backup_.load(s_);
    sched_ = Schedule{backup_sched_.next_out, sched_.out_index, sched_.last_written_step,
                      backup_sched_.clock};
    s_.clear_error();
    in_step_ = false;
    while (s_.step < failed_step)
      if (advance(true) != exit_ok) break;  // cannot happen: the replay is deterministic
    in_step_ = false;
  }
  if (rep_) rep_->clear();
  std::string where;
  const char* what = failed_step >= 0 ? "; the last good state is in " : "; the state is in ";
  if (out_.enabled() && sched_.last_written_step != s_.step) {
    if (write_output() == exit_ok) where = what + out_.last() + without_transient(s_);
  } else if (out_.enabled()) {
    where = what + out_.last();
  }
  std::fprintf(stderr, "%s: error: %s%s\n", program_.c_str(), message.c_str(), where.c_str());
  if (failed_step >= 0) summary();  // not for a failure at set-up, before the run started
  return exit_numeric;
}

void Driver::print_profile(double wall) const {
  const StateBase::Profile& p = s_.profile;
  const double own = p.rebuild + p.refresh + p.moved + p.backup + p.output;  // + set-up
  std::fprintf(stderr,
               "profile: %.3f s wall; rebuild %.3f s (%lld x: sort %.3f, permute %.3f, ghosts "
               "%.3f), refresh %.3f s (%lld x), moved %.3f s, backup %.3f s (%lld x, %.1f MB), "
               "output %.3f s (%lld x); set-up and the case's equations %.3f s\n",
               wall, p.rebuild, static_cast<long long>(p.rebuilds), p.sort, p.permute, p.ghosts,
               p.refresh, static_cast<long long>(p.refreshes), p.moved, p.backup,
               static_cast<long long>(p.backups), backup_.bytes() / 1e6, p.output,
               static_cast<long long>(p.outputs), wall - own);
}

void Driver::summary() {
  const double wall = seconds_since(wall_start_);
  if (s_.profiling) print_profile(seconds_since(program_start_));
  const std::int64_t steps = s_.step - step_start_;
  std::printf("%s\n",
              progress::summary_line(s_.n, steps, s_.t - t_start_, wall, particle_steps_).c_str());
  std::fflush(stdout);
}

std::string program_name(int argc, char** argv) {
  if (argc < 1 || !argv[0]) return "case";
  std::string p = argv[0];
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

}  // namespace

int drive(int argc, char** argv, StateBase& state, CaseHooks& hooks) {
  choose_spin_count(argv);
  Driver d(state, hooks, program_name(argc, argv));
  return d.main(argc, argv);
}

}  // namespace nrt
