// nlgran study SET_DIR -o OUT_DIR [--jobs J] [--threads N] [--quiet]
// Runs every scene of SET_DIR that has no finished run in OUT_DIR/runs (finished = written by this
// program version for the same scene text), J at a time, each as its own `nlgran run` process
// (a failure or crash stays in its run; an interrupted run resumes from its checkpoint with the
// thread count it started with); then fits the local law on the PS runs, compares every other
// run with it, and writes OUT_DIR/study.md, study.json, figures/ and reports/.
#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "apps/checkpoint_file.h"
#include "apps/commands.h"
#include "apps/study_report.h"
#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"
#include "core/run_file.h"
#include "core/scene.h"
#include "dem/contact_law.h"
#include "dem/feasibility.h"

extern char** environ;

namespace nlgran::apps {

namespace {
std::atomic<bool> g_study_stop{false};
extern "C" void on_study_signal(int) { g_study_stop = true; }

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  if (s < 90) std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 5400) std::snprintf(b, sizeof b, "%dm%02ds", int(s / 60), int(s) % 60);
  else std::snprintf(b, sizeof b, "%dh%02dm", int(s / 3600), (int(s) % 3600) / 60);
  return b;
}

struct StudyCliOptions {
  std::string set, output;
  int jobs = 1, threads = 0;
  bool quiet = false;
  double min_strain = 1.0;
  std::vector<std::string> overrides;  ///< --set over every scene of the set
};

struct Job {
  std::string name, scene_path, scene_text, run_path, log_path;
  Scene scene;
  std::string key;  ///< crc32 of program version and scene text: what "finished" means
  enum class State { finished, pending, running, done, failed } state = State::pending;
  bool resume = false;
  int resume_threads = 0;
  double cost = 0;  ///< expected grain-steps
  pid_t pid = -1;
  int fd = -1;
  std::string pending_text;  ///< partial progress line from the pipe
  double fraction = 0, seconds_left = NAN, started = 0, seconds = 0;
  std::string phase;
  int rc = 0;
  std::optional<RunData> data;  ///< a finished run's data, read once when it was found finished
};

std::string study_key(const std::string& scene_text) {
  const std::string s = std::string(NLGRAN_VERSION) + '\0' + scene_text;
  char b[16];
  std::snprintf(b, sizeof b, "%08x", unsigned(crc32_of(s.data(), s.size())));
  return b;
}

// The scene text without its seed and name lines: scenes with the same key are seeds of one flow.
std::string flow_key(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const std::size_t a = line.find_first_not_of(" \t");
    if (a != std::string::npos && (line.compare(a, 4, "seed") == 0 || line.compare(a, 4, "name") == 0 || line[a] == '#'))
      continue;
    out += line + "\n";
  }
  return out;
}

// Is RUN a finished run of this scene text by this version? (A damaged file is not.) If it is,
// its data is kept for the analysis.
bool finished_run(Job& j, std::string& why) {
  if (!path_exists(j.run_path)) return false;
  try {
    RunFile r = read_run_file(j.run_path);
    if (r.scene_text != j.scene_text) {
      why = "the scene changed since it was run";
      return false;
    }
    if (r.version != NLGRAN_VERSION) {
      why = "written by nlgran " + r.version;
      return false;
    }
    j.data = std::move(r.data);
    return true;
  } catch (const InputError& e) {
    why = e.what();
    return false;
  }
}

void start_job(Job& j, int threads, const std::vector<std::string>& set) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) throw SimulationError("cannot create a pipe for " + j.name);
  ::fcntl(pipe_fd[0], F_SETFD, FD_CLOEXEC);
  ::fcntl(pipe_fd[0], F_SETFL, O_NONBLOCK);
  const int log = ::open(j.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(j.log_path + ": cannot write the run's log");
  std::vector<std::string> args = {"nlgran", "run", j.scene_path, "-o", j.run_path, "--progress-fd",
                                   std::to_string(pipe_fd[1])};
  for (const auto& s : set) args.insert(args.end(), {"--set", s});
  if (j.resume) args.push_back("--resume");
  else args.insert(args.end(), {"--threads", std::to_string(threads)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log, 1);
  posix_spawn_file_actions_adddup2(&actions, log, 2);
  const int rc = posix_spawn(&j.pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log);
  ::close(pipe_fd[1]);
  if (rc != 0) {
    ::close(pipe_fd[0]);
    throw SimulationError("cannot start the run of " + j.name + ": " + std::strerror(rc));
  }
  j.fd = pipe_fd[0];
  j.state = Job::State::running;
  j.started = now_seconds();
}

void drain(Job& j) {
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(j.fd, buf, sizeof buf);
    if (n <= 0) break;
    j.pending_text.append(buf, std::size_t(n));
  }
  std::size_t nl;
  while ((nl = j.pending_text.find('\n')) != std::string::npos) {
    std::istringstream line(j.pending_text.substr(0, nl));
    j.pending_text.erase(0, nl + 1);
    double f, left;
    std::string phase;
    if (line >> f >> left >> phase) j.fraction = f, j.seconds_left = left, j.phase = phase;
  }
}

std::string last_lines(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t k = all.size() > std::size_t(lines) ? all.size() - std::size_t(lines) : 0; k < all.size(); ++k)
    out += "    " + all[k] + "\n";
  return out;
}

class StudyDisplay {
 public:
  StudyDisplay(bool quiet) : quiet_(quiet), terminal_(::isatty(1)) {}
  void show(const std::vector<Job>& jobs, int parallel, bool force) {
    if (quiet_) return;
    const double t = now_seconds();
    if (!terminal_ && !force && t - last_ < 60) return;
    if (terminal_ && !force && t - last_ < 1) return;
    last_ = t;
    // time left: running runs report theirs; pending ones at the observed grain-steps per second
    double rate = 0, left_running = 0, pending_cost = 0;
    int observed = 0, running = 0;
    for (const Job& j : jobs) {
      if (j.state == Job::State::running) {
        ++running;
        if (std::isfinite(j.seconds_left)) left_running += j.seconds_left;
        const double el = t - j.started;
        if (j.fraction > 0.02 && el > 5) rate += j.cost * j.fraction / el, ++observed;
      }
      if (j.state == Job::State::pending) pending_cost += j.cost;
    }
    if (observed) rate /= observed;
    if (observed == 0 && rate_ > 0) rate = rate_;
    if (observed) rate_ = rate;
    const double left = rate > 0 ? (left_running + pending_cost / rate) / std::max(1, std::min(parallel, running + 1))
                                 : NAN;
    std::ostringstream block;
    int lines = 0;
    for (const Job& j : jobs) {
      if (terminal_ || j.state == Job::State::running) {
        char b[200];
        const char* state = j.state == Job::State::finished ? "finished before"
                            : j.state == Job::State::pending ? "waiting"
                            : j.state == Job::State::done    ? "done"
                            : j.state == Job::State::failed  ? "FAILED"
                                                             : j.phase.c_str();
        if (j.state == Job::State::running)
          std::snprintf(b, sizeof b, "  %-28s %-12s %5.1f%%  %s left", j.name.c_str(), state, 100 * j.fraction,
                        clock_text(j.seconds_left).c_str());
        else if (j.state == Job::State::done || j.state == Job::State::failed)
          std::snprintf(b, sizeof b, "  %-28s %-12s in %s", j.name.c_str(), state, clock_text(j.seconds).c_str());
        else
          std::snprintf(b, sizeof b, "  %-28s %s", j.name.c_str(), state);
        block << b << (terminal_ ? "\033[K\n" : "\n");
        ++lines;
      }
    }
    block << "  study: " << running << " running, about " << clock_text(left) << " left"
          << (terminal_ ? "\033[K\n" : "\n");
    ++lines;
    if (terminal_ && drawn_ > 0) std::printf("\033[%dA", drawn_);
    std::fputs(block.str().c_str(), stdout);
    std::fflush(stdout);
    drawn_ = terminal_ ? lines : 0;
  }
  void event(const std::string& text) {
    if (quiet_) return;
    if (terminal_) return;  // the block shows it
    std::printf("%s\n", text.c_str());
    std::fflush(stdout);
  }

 private:
  bool quiet_, terminal_;
  double last_ = -1e9, rate_ = 0;
  int drawn_ = 0;
};

int study_command(const StudyCliOptions& o) {
  // ---- the set: every scene read and checked before anything runs
  DIR* dir = ::opendir(o.set.c_str());
  if (!dir) throw InputError(o.set + ": not a directory of scenes");
  std::vector<std::string> files;
  while (const dirent* e = ::readdir(dir)) {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.compare(n.size() - 5, 5, ".toml") == 0) files.push_back(n);
  }
  ::closedir(dir);
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(o.set + ": no scene files (*.toml)");
  check_output_path(o.output, "study directory", OutputKind::directory);
  std::vector<Job> jobs;
  for (const auto& f : files) {
    Job j;
    j.name = f.substr(0, f.size() - 5);
    j.scene_path = o.set + "/" + f;
    j.scene = read_scene(j.scene_path, SceneNeeds{true, true}, o.overrides);
    j.scene_text = j.scene.source_text;  // the effective scene (the file's text unless --set)
    dem::check_feasible(j.scene);
    j.run_path = o.output + "/runs/" + j.name + ".h5";
    j.log_path = o.output + "/runs/" + j.name + ".log";
    j.key = study_key(j.scene_text);
    j.cost = expected_grain_count(j.scene) * (j.scene.run.warmup + j.scene.run.duration) / dem::time_step(j.scene);
    jobs.push_back(std::move(j));
  }
  ensure_directory(o.output);
  ensure_directory(o.output + "/runs");
  const int threads = o.threads > 0 ? o.threads : std::max(1, max_threads() / o.jobs);
  int to_run = 0;
  for (Job& j : jobs) {
    std::string why;
    if (finished_run(j, why)) {
      j.state = Job::State::finished;
      continue;
    }
    if (!why.empty() && !o.quiet) std::printf("%s: rerun (%s)\n", j.run_path.c_str(), why.c_str());
    const std::string cp = checkpoint_path(j.run_path);
    if (path_exists(cp)) {
      try {
        read_checkpoint(cp, j.scene, j.resume_threads);
        j.resume = true;
      } catch (const InputError& e) {
        if (!o.quiet) std::printf("%s: not resumable (%s): starting again\n", cp.c_str(), e.what());
        std::remove(cp.c_str());
      }
    }
    ++to_run;
  }
  if (!o.quiet)
    std::printf("nlgran study: %zu scenes in %s, %d to run (%d at a time, %d thread%s each) -> %s/\n", jobs.size(),
                o.set.c_str(), to_run, o.jobs, threads, threads == 1 ? "" : "s", o.output.c_str());

  // ---- the runs, the largest first (the shortest total time for J at a time)
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < jobs.size(); ++k) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  std::signal(SIGINT, on_study_signal);
  std::signal(SIGTERM, on_study_signal);
  StudyDisplay display(o.quiet);
  bool forwarded = false;
  for (;;) {
    int running = 0;
    for (const Job& j : jobs) running += j.state == Job::State::running;
    if (!g_study_stop)
      for (std::size_t k : order) {
        Job& j = jobs[k];
        if (running >= o.jobs) break;
        if (j.state != Job::State::pending) continue;
        start_job(j, threads, o.overrides);
        display.event("  " + j.name + ": started" + (j.resume ? " (resuming its checkpoint)" : ""));
        ++running;
      }
    if (running == 0) break;
    if (g_study_stop && !forwarded) {  // children of a terminal got SIGINT too; others need telling
      for (const Job& j : jobs)
        if (j.state == Job::State::running) ::kill(j.pid, SIGTERM);
      forwarded = true;
    }
    std::vector<pollfd> fds;
    for (const Job& j : jobs)
      if (j.state == Job::State::running) fds.push_back({j.fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), 1000);
    for (Job& j : jobs) {
      if (j.state != Job::State::running) continue;
      drain(j);
      int status = 0;
      if (::waitpid(j.pid, &status, WNOHANG) != j.pid) continue;
      drain(j);
      ::close(j.fd);
      j.seconds = now_seconds() - j.started;
      j.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      j.state = j.rc == 0 ? Job::State::done : Job::State::failed;
      display.event("  " + j.name + (j.rc == 0 ? ": done in " : ": FAILED (exit " + std::to_string(j.rc) + ") after ") +
                    clock_text(j.seconds));
    }
    display.show(jobs, o.jobs, false);
  }
  display.show(jobs, o.jobs, true);
  int failed = 0;
  bool interrupted = false;
  for (const Job& j : jobs) {
    if (j.state != Job::State::failed) continue;
    if (j.rc == 130) {
      interrupted = true;
      continue;
    }
    ++failed;
    std::fprintf(stderr, "nlgran: run %s failed (exit %d); the end of %s:\n%s", j.name.c_str(), j.rc,
                 j.log_path.c_str(), last_lines(j.log_path, 5).c_str());
  }
  if (g_study_stop || interrupted) {
    std::fprintf(stderr, "nlgran: study interrupted: the finished runs and the checkpoints are in %s/runs; "
                         "the same command continues\n", o.output.c_str());
    return 130;
  }

  // ---- the analysis of every finished run
  // seeds of one flow (scenes that differ only in seed and name) are studied as one flow
  std::vector<compare::StudyRun> runs;
  std::vector<StudyRunInfo> info;
  std::vector<std::string> groups;
  std::vector<std::vector<std::size_t>> members;
  std::vector<RunData> data(jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    if (j.state != Job::State::finished && j.state != Job::State::done) continue;
    data[k] = j.data ? std::move(*jobs[k].data) : read_run_file(j.run_path).data;
    info.push_back({j.name, j.scene_path, j.run_path, j.key, j.state == Job::State::finished,
                    geometry_key(j.scene.geometry), data[k].stats, data[k].steady, j.name});
    const std::string g = flow_key(j.scene_text);
    const auto it = std::find(groups.begin(), groups.end(), g);
    if (it == groups.end()) groups.push_back(g), members.push_back({k});
    else members[std::size_t(it - groups.begin())].push_back(k);
  }
  for (const auto& m : members) {
    const Job& first = jobs[m.front()];
    if (m.size() == 1) {
      runs.push_back({first.name, first.scene, std::move(data[m.front()])});
      continue;
    }
    std::vector<const RunData*> seeds;
    std::string names;
    for (std::size_t k : m) seeds.push_back(&data[k]), names += (names.empty() ? "" : ", ") + jobs[k].name;
    if (!o.quiet) std::printf("%s: %zu seeds of one flow (%s), merged\n", first.name.c_str(), m.size(), names.c_str());
    const std::string merged = first.name + "+" + std::to_string(m.size() - 1) + "seeds";
    for (auto& i : info)
      for (std::size_t k : m)
        if (i.name == jobs[k].name) i.studied_as = merged;
    runs.push_back({merged, first.scene, compare::merge_seeds(seeds)});
  }
  compare::StudyOptions options;
  options.min_strain = o.min_strain;
  compare::StudyResult result = compare::analyse_study(runs, options);
  if (!o.quiet) std::printf("sensitivity: the study again with P = mean pressure, statics on the measured separation, wall margins 1 and 4 d\n");
  result.sensitivity = compare::sensitivity(runs, result);
  const StudyOutput written = write_study(o.output, result, info);
  if (!o.quiet) {
    std::printf("\nstudy: %s (and %s); %zu figures in %s/figures\n", written.markdown.c_str(), written.json.c_str(),
                written.figures.size(), o.output.c_str());
    int n[4] = {0, 0, 0, 0};
    for (const auto& c : result.claims)
      ++n[c.verdict == "reproduced" ? 0 : c.verdict == "partly" ? 1 : c.verdict == "not reproduced" ? 2 : 3];
    std::printf("claims: %d reproduced, %d partly, %d not reproduced, %d not measured\n", n[0], n[1], n[2], n[3]);
    if (!written.plotted) std::printf("gnuplot failed or is missing: the figures' scripts and data are kept\n");
  }
  if (failed) {
    std::fprintf(stderr, "nlgran: %d run%s failed; the study used the others\n", failed, failed == 1 ? "" : "s");
    return 3;
  }
  return 0;
}
}  // namespace

void add_study_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<StudyCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Run a set of scenes (what is not done yet), fit, compare, and write the study's figures and claims");
  cmd->add_option("set", opts->set, "Directory of scenes (TOML), e.g. scenes/study-quick")->required();
  cmd->add_option("-o,--output", opts->output, "Study directory (runs/, reports/, figures/, study.md, study.json)")
      ->required();
  cmd->add_option("--jobs", opts->jobs, "Runs at a time")->check(CLI::Range(1, 64));
  cmd->add_option("--threads", opts->threads, "threads per run (default: cores / jobs)")
      ->check(CLI::Range(1, max_threads()));
  cmd->add_option("--min-strain", opts->min_strain,
                  "Quote MSD-based values (D, onset, caging) of strips strained at least this much")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors");
  add_set_option(cmd, opts->overrides);
  cmd->callback([opts, &action] { action = [opts] { return study_command(*opts); }; });
}

}  // namespace nlgran::apps
