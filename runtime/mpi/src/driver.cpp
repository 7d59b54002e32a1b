// nrt::mpi::drive: the serial driver's time loop (runtime/src/driver.cpp) with collective
// set-up, agreement on dt, signals, backups and failures, and collective output.
#include "nrt/mpi/driver.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <variant>

#include <fmt/format.h>

#include "nrt/mpi/io.hpp"
#include "nrt/mpi/reduce.hpp"
#include "src/cli.hpp"
#include "src/output.hpp"
#include "src/progress.hpp"
#include "src/snapshot.hpp"

namespace nrt::mpi {
namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // a second signal kills at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr int exit_ok = 0, exit_user = 1, exit_numeric = 2, exit_signal = 130;

/// The output series: nothing, CASE.h5 (collective) or one VTK piece per rank + CASE.pvd.
class Series {
 public:
  std::optional<io::Error> open(const Comm& c, Format format, const std::string& dir,
                                const std::string& name, bool restart, std::int64_t first_index) {
    format_ = format;
    if (format == Format::none) return std::nullopt;
    if (format != Format::hdf5)
      return vtk_.open(c, dir, name, format == Format::vtk_binary, restart, first_index);
    std::string e = agree_error(
        c, c.root() ? io::ensure_directory(dir).value_or(io::Error{}).message : std::string());
    if (!e.empty()) return io::Error{e};
    h5_name_ = dir + "/" + name + ".h5";
    return h5_.open(c, h5_name_, restart);
  }
  std::optional<io::Error> write(const io::SnapshotView& v, std::string& file) {
    if (format_ == Format::none) return std::nullopt;
    if (format_ == Format::hdf5) {
      if (auto e = h5_.append(v)) return e;
      file = h5_name_ + ":" + io::step_name(v.output_index);
    } else if (auto e = vtk_.append(v, file)) {
      return e;
    }
    last_ = file;
    return std::nullopt;
  }
  bool enabled() const { return format_ != Format::none; }
  const std::string& last() const { return last_; }

 private:
  Format format_ = Format::none;
  std::string h5_name_, last_;
  H5Series h5_;
  VtkSeries vtk_;
};

/// The driver's own run state: output schedule and counters (replicated on every rank).
struct Schedule {
  double next_out = 0.0;
  std::int64_t out_index = 0;
  std::int64_t last_written_step = -1;
  OutputClock clock;
};

class Driver {
 public:
  Driver(StateBase& s, Hooks& h, std::string program)
      : s_(s), h_(h), c_(h.comm()), program_(std::move(program)) {}
  int main(int argc, char** argv);

 private:
  /// Prints "PROGRAM: error: MESSAGE" on rank 0 (every rank has the same message).
  int fail_user(const std::string& message, bool with_usage = false);
  /// Collective: exit_user (printed once) when any rank has an error message, else exit_ok.
  int agree_user(const std::string& mine, const std::string& prefix = {});
  int parse_flags(int argc, char** argv);
  int prepare();
  int restore_from(const std::string& file);
  int open_output();
  int run_loop();
  /// One step of the schedule (dt agreed and clipped, Case::step, time, output when due).
  int advance(bool replay);
  int write_output();
  int numerical_failure(std::int64_t failed_step);
  bool schedule_next_output();
  /// Collective, before each step: the signal and backup decisions of every rank, and the
  /// particle count. Returns the agreed signal (0: none).
  int synchronise();
  void summary();
  std::int64_t last_step() const {
    std::int64_t last = info_.end_steps;
    if (opt_.max_steps && (last < 0 || s_.step + *opt_.max_steps < last))
      last = s_.step + *opt_.max_steps;
    return last;
  }

  StateBase& s_;
  Hooks& h_;
  Comm c_;
  std::string program_;
  cli::Options opt_;
  RunInfo info_;
  Series out_;
  Schedule sched_, backup_sched_;
  Backup backup_;
  std::optional<progress::Reporter> rep_;
  double end_time_ = 0.0;
  double t_start_ = 0.0, particle_steps_ = 0.0;
  std::int64_t step_start_ = 0, total_ = 0;
  Clock::time_point wall_start_;
  double backup_cost_ = 0.0, since_backup_ = 0.0;
  bool want_backup_ = true;
  int signal_ = 0;
  bool restarted_ = false;
  bool in_step_ = false;
};

int Driver::fail_user(const std::string& message, bool with_usage) {
  if (!c_.root()) return exit_user;
  if (rep_) rep_->clear();
  std::fprintf(stderr, "%s: error: %s\n", program_.c_str(), message.c_str());
  if (with_usage) std::fprintf(stderr, "%s", cli::usage(program_, s_.params).c_str());
  std::fflush(stderr);
  return exit_user;
}

int Driver::agree_user(const std::string& mine, const std::string& prefix) {
  const std::string e = agree_error(c_, mine);
  return e.empty() ? exit_ok : fail_user(prefix + e);
}

int Driver::parse_flags(int argc, char** argv) {
  const std::string err = cli::parse(argc, argv, opt_);
  for (const auto& [name, value] : opt_.sets) s_.overrides.push_back({name, value, false});
  h_.init();
  if (opt_.help) {
    if (c_.root()) std::printf("%s", cli::usage(program_, s_.params).c_str());
    return -1;
  }
  if (!err.empty()) return fail_user(err, true);
  for (const auto& o : s_.overrides)
    if (!o.used) {
      std::string known;
      for (const auto& p : s_.params) known += (known.empty() ? "" : ", ") + p.name;
      return fail_user(fmt::format("--set {}: no param of that name (params: {})", o.name,
                                   known.empty() ? "none" : known));
    }
  return exit_ok;
}

int Driver::main(int argc, char** argv) {
  install_signal_handlers();
  set_program(program_);
  const int rc = parse_flags(argc, argv);
  if (rc != exit_ok) return rc < 0 ? exit_ok : rc;
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
  s_.profiling = std::getenv("NRT_PROFILE") != nullptr;
  if (int r = prepare(); r != exit_ok) return r;
  return run_loop();
}

int Driver::restore_from(const std::string& file) {
  const bool h5 = file.find(".h5") != std::string::npos;
  auto got = h5 ? read_h5_share(c_, file) : read_vtk_share(c_, file);
  if (auto* e = std::get_if<io::Error>(&got)) return fail_user("--restart: " + e->message);
  const io::Snapshot& snap = std::get<io::Snapshot>(got);
  if (std::string e = h_.restore(snap); !e.empty())
    return fail_user(fmt::format("--restart {}: {}", file, e));
  auto state = [&](const char* name, double fallback) {
    const io::Global* g = snap.find_state(name);
    return g ? g->value[0] : fallback;
  };
  sched_.next_out = state("next_output", s_.t);
  if (snap.find_state("output_count"))  // the serial driver's names for its OutputClock
    sched_.clock.restore({state("output_anchor", 0.0), state("output_interval", 0.0),
                          static_cast<std::int64_t>(state("output_count", 0.0))});
  sched_.out_index = snap.output_index + 1;
  sched_.last_written_step = s_.step;
  restarted_ = true;
  return exit_ok;
}

int Driver::open_output() {
  const Format format = opt_.format ? *opt_.format : info_.format;
  const std::string dir = opt_.out ? *opt_.out : info_.name + "_out";
  if (auto e = out_.open(c_, format, dir, info_.name, restarted_, sched_.out_index))
    return fail_user(e->message);
  return exit_ok;
}

int Driver::prepare() {
  if (opt_.restart)
    if (int rc = restore_from(*opt_.restart); rc != exit_ok) return rc;
  info_ = h_.setup();
  if (opt_.seed)
    s_.seed = *opt_.seed;
  else if (!restarted_)
    s_.seed = info_.seed;
  end_time_ = opt_.end_time ? *opt_.end_time : info_.end_time;
  if (!restarted_) {
    h_.create();
    if (int rc = agree_user(s_.has_error() ? s_.error() : std::string()); rc != exit_ok) return rc;
  }
  h_.distribute();
  if (int rc = open_output(); rc != exit_ok) return rc;
  rep_.emplace(isatty(2) != 0, opt_.quiet || !c_.root());
  rep_->start(s_.t, s_.step, end_time_, last_step());
  if (first_failure(c_, s_.check_all_finite("the initial values")) >= 0)
    return numerical_failure(-1);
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
  const std::int64_t removed = sum_i64(c_, s_.removed);
  if (!out_.enabled()) {
    sched_.last_written_step = s_.step;
    return exit_ok;
  }
  io::SnapshotView v;
  h_.output_view(v);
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
  const OutputClock::State clock = sched_.clock.state();
  add("next_output", sched_.next_out);
  add("next_id", static_cast<double>(s_.next_id));
  add("removed", static_cast<double>(removed));
  add("seed_lo", static_cast<double>(s_.seed & 0xffffffffULL));
  add("seed_hi", static_cast<double>(s_.seed >> 32));
  add("output_anchor", clock.anchor);
  add("output_interval", clock.interval);
  add("output_count", static_cast<double>(clock.count));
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
  const double user_dt = agree_dt(c_, *s_.user_dt);  // the same on every rank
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
  in_step_ = true;
  if (h_.step() != Status::ok) return exit_numeric;
  in_step_ = false;
  s_.t = hit ? target : s_.t + dt;
  ++s_.step;
  if (!replay) particle_steps_ += static_cast<double>(total_);
  if (hit && s_.t == sched_.next_out) {
    const bool scheduled = schedule_next_output();
    if (!replay)
      if (int rc = write_output(); rc != exit_ok) return rc;
    if (!scheduled) return exit_numeric;
  }
  return exit_ok;
}

int Driver::synchronise() {
  std::int64_t mine[2] = {static_cast<std::int64_t>(g_signal), want_backup_ ? 1 : 0}, all[2] = {};
  MPI_Allreduce(mine, all, 2, MPI_INT64_T, MPI_MAX, c_.comm);
  total_ = sum_i64(c_, s_.n);
  if (all[1] != 0) {  // every rank backs up at the same step (a failure replays from there)
    const auto t0 = Clock::now();
    backup_.save(s_);
    backup_sched_ = sched_;
    backup_cost_ = seconds_since(t0);
    since_backup_ = 0.0;
    want_backup_ = false;
    s_.profile.backup += backup_cost_;
    ++s_.profile.backups;
  }
  return static_cast<int>(all[0]);
}

int Driver::run_loop() {
  t_start_ = s_.t;
  step_start_ = s_.step;
  wall_start_ = Clock::now();
  rep_->start(s_.t, s_.step, end_time_, last_step());
  int rc = exit_ok;
  while (rc == exit_ok) {
    if (s_.t >= end_time_) break;
    if (info_.end_steps >= 0 && s_.step >= info_.end_steps) break;
    if (opt_.max_steps && s_.step - step_start_ >= *opt_.max_steps) break;
    if ((signal_ = synchronise()) != 0) break;
    const std::int64_t k = s_.step;
    const auto t0 = Clock::now();
    rc = advance(false);
    if (rc == exit_numeric) return numerical_failure(k);
    if (rc != exit_ok) return rc;
    // Backups cost at most ~1% of the stepping time (decided by the slowest rank's clock).
    since_backup_ += seconds_since(t0);
    want_backup_ = since_backup_ >= 100.0 * backup_cost_;
    rep_->step(s_.t, s_.step, particle_steps_);
  }
  if (sched_.last_written_step != s_.step)
    if (int w = write_output(); w != exit_ok) return w;
  rep_->clear();
  if (signal_ != 0 && c_.root())
    std::fprintf(stderr, "%s: interrupted by signal %d at step %lld, t = %.17g%s\n",
                 program_.c_str(), signal_, static_cast<long long>(s_.step), s_.t,
                 out_.enabled() ? fmt::format("; state written to {}", out_.last()).c_str() : "");
  summary();
  return signal_ != 0 ? exit_signal : exit_ok;
}

/// A step failed on some rank (every rank returned from it at the same point: the checks are
/// collective) at step `failed_step` (-1: at set-up): bring back the state at the start of that
/// step (backup + replay on every rank), write it, print the lowest failing rank's message.
int Driver::numerical_failure(std::int64_t failed_step) {
  const int who = first_failure(c_, !s_.has_error());
  const std::string message = s_.has_error() ? s_.error() : "a step failed";
  if (in_step_) {
    backup_.load(s_);
    h_.distribute();  // the grid may have been re-cut since the backup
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
  if (c_.rank == (who < 0 ? 0 : who)) {
    std::fprintf(stderr, "%s: error: rank %d: %s%s\n", program_.c_str(), c_.rank, message.c_str(),
                 where.c_str());
    std::fflush(stderr);
  }
  if (failed_step >= 0) summary();
  return exit_numeric;
}

void Driver::summary() {
  const double wall = seconds_since(wall_start_);
  const std::int64_t particles = sum_i64(c_, s_.n);
  const std::int64_t rebalances = max_i64(c_, h_.rebalances());
  if (!c_.root()) return;
  if (s_.profiling)
    std::fprintf(stderr,
                 "profile (rank 0): %.3f s wall; output %.3f s (%lld x), backup %.3f s; "
                 "%lld re-cuts of the decomposition over %d ranks\n",
                 wall, s_.profile.output, static_cast<long long>(s_.profile.outputs),
                 s_.profile.backup, static_cast<long long>(rebalances), c_.size);
  // summary_line takes an int count: print the 64-bit total in its place.
  std::string line =
      progress::summary_line(0, s_.step - step_start_, s_.t - t_start_, wall, particle_steps_);
  line = fmt::format("{}{}", particles, line.substr(1));
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

std::string program_name(int argc, char** argv) {
  if (argc < 1 || !argv[0]) return "case";
  std::string p = argv[0];
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

}  // namespace

int drive(int argc, char** argv, StateBase& state, Hooks& hooks) {
  Driver d(state, hooks, program_name(argc, argv));
  const int rc = d.main(argc, argv);
  int worst = rc;  // every rank returns the same code (they agree already; this makes sure)
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, hooks.comm().comm);
  return worst;
}

}  // namespace nrt::mpi
