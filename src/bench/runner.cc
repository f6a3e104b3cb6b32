#include "bench/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <csignal>
#include <cstring>
#include <set>
#include <thread>

#include "bench/progress.h"
#include "common/elapsed.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/log.h"

namespace kittwin::bench {

namespace fs = std::filesystem;

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] {
    return InputError("option --shard: value '" + text +
                      "' must be K/N with 0 <= K < N (e.g. 0/4 runs iterations 0, 4, 8, ...)");
  };
  if (slash == std::string::npos) throw bad();
  Shard s;
  try {
    size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw bad();
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) throw bad();
  return s;
}

RunInfo ReadRunInfo(const fs::path& dir) {
  const fs::path p = dir / "run.json";
  const std::string text = ReadTextFile(p);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(p.string() + ": not valid JSON");
  return RunInfo::FromJson(j, p.string());
}

namespace {

void WriteRunJson(const fs::path& dir, const RunInfo& info, const Shard& shard, int jobs) {
  nlohmann::ordered_json j = info.ToJson();
  j["shard"] = shard.ToString();
  j["jobs"] = jobs;
  WriteFileAtomic(dir / "run.json", j.dump(2) + "\n");
}

Shard ReadShard(const fs::path& dir) {
  const fs::path p = dir / "run.json";
  nlohmann::json j = nlohmann::json::parse(ReadTextFile(p), nullptr, false);
  if (j.is_discarded() || !j.contains("shard") || !j["shard"].is_string()) {
    throw InputError(p.string() + ": key 'shard' missing");
  }
  return ParseShard(j["shard"].get<std::string>());
}

// Ctrl-C: the first SIGINT lets the attempt in progress end, drops its iteration (a resumed run
// does it again) and stops the run; a second one ends the process at once.
volatile std::sig_atomic_t g_interrupts = 0;

extern "C" void OnInterrupt(int) {
  g_interrupts = g_interrupts + 1;
  if (g_interrupts >= 2) {
    ::signal(SIGINT, SIG_DFL);
    ::raise(SIGINT);
  }
}

// Thrown through the iteration by the sink when an attempt ends after an interrupt; not a
// std::exception, so that only RunSerial's boundary takes it (it is not a broken iteration).
struct Interrupted {};

class InterruptHandler {
 public:
  InterruptHandler() {
    g_interrupts = 0;
    struct sigaction sa {};
    sa.sa_handler = OnInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &sa, &old_);
  }
  ~InterruptHandler() { ::sigaction(SIGINT, &old_, nullptr); }
  static bool Interrupted() { return g_interrupts > 0; }

 private:
  struct sigaction old_ {};
};

class LogSink : public AttemptSink {
 public:
  LogSink(RunLogWriter& writer, int iteration, std::function<void(const AttemptRecord&)> on_record)
      : writer_(writer), iteration_(iteration), on_record_(std::move(on_record)) {}
  void Record(const AttemptRecord& attempt) override {
    if (InterruptHandler::Interrupted()) throw Interrupted{};
    AttemptRecord a = attempt;
    a.iteration = iteration_;
    a.order = static_cast<int>(recorded_.size());
    writer_.Append(a);
    recorded_.push_back(a);
    on_record_(a);
  }
  const std::vector<AttemptRecord>& recorded() const { return recorded_; }

 private:
  RunLogWriter& writer_;
  int iteration_;
  std::function<void(const AttemptRecord&)> on_record_;
  std::vector<AttemptRecord> recorded_;
};

// Completed iterations found in a run directory: its own log and those of its workers.
RunLog GatherDone(const fs::path& dir) {
  RunLog done = ReadRunLog(dir / "attempts.jsonl");
  const fs::path jobs = dir / "jobs";
  std::error_code ec;
  if (fs::is_directory(jobs, ec)) {
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(jobs)) {
      if (e.is_directory()) subs.push_back(e.path());
    }
    std::sort(subs.begin(), subs.end());
    for (const auto& s : subs) done.Absorb(ReadRunLog(s / "attempts.jsonl"));
  }
  return done;
}

RunLog Filter(const RunLog& log, const Shard& shard, int iterations) {
  RunLog out;
  for (const auto& r : log.iterations) {
    if (shard.Contains(r.iteration) && r.iteration < iterations) out.iterations.push_back(r);
  }
  std::set<int> keep;
  for (const auto& r : out.iterations) keep.insert(r.iteration);
  for (const auto& a : log.attempts) {
    if (keep.count(a.iteration)) out.attempts.push_back(a);
  }
  out.Sort();
  return out;
}

void CopyPictures(const RunLog& log, const fs::path& from, const fs::path& to) {
  for (const auto& r : log.iterations) {
    for (const auto& pic : r.pictures) {
      const fs::path src = from / pic, dst = to / pic;
      std::error_code ec;
      if (!fs::exists(src, ec) || fs::equivalent(from, to, ec)) continue;
      fs::create_directories(dst.parent_path(), ec);
      fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec);
    }
  }
}

ProgressDisplay::Style StyleFor(ProgressMode mode) {
  switch (mode) {
    case ProgressMode::kBar:
      return ProgressDisplay::Style::kBar;
    case ProgressMode::kLines:
      return ProgressDisplay::Style::kLines;
    case ProgressMode::kQuiet:
      return ProgressDisplay::Style::kQuiet;
    case ProgressMode::kAuto:
      break;
  }
  return ProgressDisplay::AutoStyle();
}

int ShardSize(const Shard& s, int iterations) {
  int n = 0;
  for (int i = 0; i < iterations; ++i) n += s.Contains(i) ? 1 : 0;
  return n;
}

struct Counts {
  int success = 0, counted = 0;
  void Add(const AttemptRecord& a) {
    if (a.cause == FailureCause::kPlanner) return;
    ++counted;
    if (a.success()) ++success;
  }
};

// Runs iteration i into `writer` and returns its record. Throws Interrupted (the iteration is
// then incomplete in the log and a resumed run does it again).
IterationRecord RunIteration(const BenchOptions& o, IterationRunner& runner, RunLogWriter& writer,
                             int i, const std::function<void(const AttemptRecord&)>& on_record) {
  const int parts = static_cast<int>(o.info.part_names.size());
  LogSink sink(writer, i, on_record);
  IterationRecord rec;
  rec.iteration = i;
  const fs::path picture_dir = i < o.picture_iterations
                                   ? fs::path("pictures") / ("iteration_" + std::to_string(i))
                                   : fs::path();
  const auto t0 = std::chrono::steady_clock::now();
  // The one place besides main() where exceptions are caught: a broken iteration is recorded
  // with its error and the run goes on.
  try {
    IterationOutcome out = runner.Run(i, o.out_dir, picture_dir, sink);
    rec.sim_s = out.sim_s;
    rec.timing_s = out.timing_s;
    rec.pictures = out.pictures;
    rec.disturbed = out.disturbed;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    rec.broken = true;
    rec.error = e.what();
  } catch (...) {
    rec.broken = true;
    rec.error = "unknown exception";
  }
  if (rec.broken) KITTWIN_LOG(kWarn, "iteration " << i << " broken: " << rec.error);
  // Parts the iteration did not get to are recorded too, so every iteration has one attempt
  // per part: broken when it threw, other when the runner skipped them.
  std::set<int> seen;
  for (const auto& a : sink.recorded()) seen.insert(a.part);
  for (int p = 0; p < parts; ++p) {
    if (seen.count(p)) continue;
    AttemptRecord a;
    a.part = p;
    a.part_name = o.info.part_names[p];
    a.cause = rec.broken ? FailureCause::kBroken : FailureCause::kOther;
    a.note = rec.broken ? rec.error : "not attempted";
    sink.Record(a);
  }
  rec.attempts = static_cast<int>(sink.recorded().size());
  rec.wall_s = SecondsSince(t0);
  writer.Append(rec);
  return rec;
}

int RunSerial(const BenchOptions& o, IterationRunner& runner, const RunLog& done,
              std::chrono::steady_clock::time_point start) {
  const fs::path log_path = o.out_dir / "attempts.jsonl";
  WriteRunLog(log_path, done);
  const int parts = static_cast<int>(o.info.part_names.size());
  ProgressDisplay progress(StyleFor(o.progress), ShardSize(o.shard, o.info.iterations), parts);
  Counts counts;
  for (const auto& a : done.attempts) counts.Add(a);
  int done_count = static_cast<int>(done.iterations.size());
  bool interrupted = false;
  try {
    RunLogWriter writer(log_path);
    for (int i = 0; i < o.info.iterations; ++i) {
      if (!o.shard.Contains(i) || done.HasIteration(i)) continue;
      if (InterruptHandler::Interrupted()) throw Interrupted{};
      progress.Update(done_count, 0, counts.success, counts.counted);
      int placed = 0;
      const IterationRecord rec = RunIteration(o, runner, writer, i, [&](const AttemptRecord& a) {
        counts.Add(a);
        placed += a.success() ? 1 : 0;
        progress.Update(done_count, a.order + 1, counts.success, counts.counted);
      });
      progress.IterationDone(i, placed, rec.attempts, rec.broken, ++done_count);
    }
  } catch (const Interrupted&) {
    interrupted = true;
  }
  progress.Finish();
  if (interrupted) return kExitInterrupted;
  const RunLog log = ReadRunLog(log_path);
  WriteResults(o.out_dir, o.info, log, {SecondsSince(start), 1});
  return 0;
}

int RunParallel(const BenchOptions& o, const RunLog& done,
                std::chrono::steady_clock::time_point start) {
  const int J = o.jobs;
  struct Worker {
    fs::path dir;
    Shard shard;
    pid_t pid = -1;
    int status = 0;
    bool running = false;
  };
  std::vector<Worker> workers(J);
  for (int j = 0; j < J; ++j) {
    Worker& w = workers[j];
    w.dir = o.out_dir / "jobs" / std::to_string(j);
    w.shard = {o.shard.index + o.shard.count * j, o.shard.count * J};
    EnsureDirectory(w.dir);
    // A worker resumes from what any earlier run (whatever its number of jobs) completed.
    WriteRunLog(w.dir / "attempts.jsonl", Filter(done, w.shard, o.info.iterations));
    WriteRunJson(w.dir, o.info, w.shard, 1);
  }
  for (Worker& w : workers) {
    std::vector<std::string> args;
    args.push_back(o.self_exe.string());
    for (const auto& a : o.worker_args) args.push_back(a);
    for (const std::string& a :
         {std::string("--out"), w.dir.string(), std::string("--shard"), w.shard.ToString(),
          std::string("--jobs"), std::string("1"), std::string("--progress"), std::string("quiet"),
          std::string("--resume"), std::string("--pictures"),
          std::to_string(o.picture_iterations)}) {
      args.push_back(a);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (w.dir / "worker.log").string();
    const pid_t parent = ::getpid();
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw RuntimeFailure(std::string("cannot fork a worker: ") + std::strerror(errno));
    if (pid == 0) {
      // Only async-signal-safe calls between fork and exec. A worker dies with its parent.
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(127);
      // Its own process group: a Ctrl-C reaches the parent only, which passes it on once.
      ::setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
        ::close(fd);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    w.pid = pid;
    w.running = true;
  }
  const int parts = static_cast<int>(o.info.part_names.size());
  ProgressDisplay progress(StyleFor(o.progress), ShardSize(o.shard, o.info.iterations), parts);
  int reported = -1;
  std::sig_atomic_t forwarded = 0;
  for (;;) {
    if (g_interrupts > forwarded) {
      forwarded = g_interrupts;
      for (const Worker& w : workers)
        if (w.running) ::kill(w.pid, SIGINT);
    }
    int running = 0;
    for (Worker& w : workers) {
      if (!w.running) continue;
      int status = 0;
      const pid_t r = ::waitpid(w.pid, &status, WNOHANG);
      if (r == w.pid) {
        w.running = false;
        w.status = status;
      } else {
        ++running;
      }
    }
    // Progress from the workers' logs (complete iterations only: cheap at these sizes).
    RunLog now;
    for (const Worker& w : workers) now.Absorb(ReadRunLog(w.dir / "attempts.jsonl"));
    Counts counts;
    for (const auto& a : now.attempts) counts.Add(a);
    const int done_count = static_cast<int>(now.iterations.size());
    progress.Update(done_count, 0, counts.success, counts.counted);
    if (done_count != reported && StyleFor(o.progress) == ProgressDisplay::Style::kLines) {
      std::fprintf(stderr, "kittwin bench: %d of %d iterations done (%d jobs)\n", done_count,
                   ShardSize(o.shard, o.info.iterations), J);
    }
    reported = done_count;
    if (running == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  progress.Finish();
  if (InterruptHandler::Interrupted()) return kExitInterrupted;
  int rc = 0;
  RunLog all;
  for (const Worker& w : workers) {
    // A worker with broken iterations exits 3: they are counted from the merged log.
    const int code = WIFEXITED(w.status) ? WEXITSTATUS(w.status) : -1;
    if (code != 0 && code != kExitBroken) {
      std::fprintf(stderr, "kittwin bench: worker %s (shard %s) failed (%s %d); see %s\n",
                   w.dir.filename().c_str(), w.shard.ToString().c_str(),
                   WIFEXITED(w.status) ? "exit code" : "signal",
                   WIFEXITED(w.status) ? WEXITSTATUS(w.status) : WTERMSIG(w.status),
                   (w.dir / "worker.log").c_str());
      rc = 1;
    }
    const RunLog part = ReadRunLog(w.dir / "attempts.jsonl");
    CopyPictures(part, w.dir, o.out_dir);
    all.Absorb(part);
  }
  all = Filter(all, o.shard, o.info.iterations);
  WriteRunLog(o.out_dir / "attempts.jsonl", all);
  WriteResults(o.out_dir, o.info, all, {SecondsSince(start), J});
  return rc;
}

// The run's last line, and its exit code: interrupted (how to go on), or how many iterations
// ran and broke (kExitBroken when some did, unless a worker failed: 1).
int EndOfRun(const BenchOptions& o, int rc) {
  const int total = ShardSize(o.shard, o.info.iterations);
  if (rc == kExitInterrupted) {
    const RunLog done = Filter(GatherDone(o.out_dir), o.shard, o.info.iterations);
    std::string cmd = "kittwin";
    for (const std::string& a : o.worker_args) cmd += " " + a;
    cmd += " --out " + o.out_dir.string() + " --jobs " + std::to_string(o.jobs);
    if (o.shard.count > 1) cmd += " --shard " + o.shard.ToString();
    std::printf("kittwin bench: interrupted: %zu of %d iterations complete in %s (kept); "
                "continue with the same command and --resume:\n  %s --resume\n",
                done.iterations.size(), total, o.out_dir.c_str(), cmd.c_str());
    return rc;
  }
  const RunLog log = ReadRunLog(o.out_dir / "attempts.jsonl");
  int broken = 0;
  for (const auto& r : log.iterations) broken += r.broken ? 1 : 0;
  if (rc == 0 && broken > 0) rc = kExitBroken;
  std::printf("kittwin bench: %s/report.md (summary.json, attempts.jsonl, timing.json): "
              "%zu of %d iterations ran, %d broken\n",
              o.out_dir.c_str(), log.iterations.size(), total, broken);
  return rc;
}

}  // namespace

int RunBench(const BenchOptions& o, IterationRunner* runner) {
  const auto start = std::chrono::steady_clock::now();
  if (o.out_dir.empty()) throw InputError("option --out: a directory is required");
  if (o.jobs < 1 || o.jobs > 256) {
    throw InputError("option --jobs: value " + std::to_string(o.jobs) + " must be in [1, 256]");
  }
  if (o.info.iterations < 1) {
    throw InputError("option --iterations: value " + std::to_string(o.info.iterations) +
                     " must be at least 1");
  }
  if (o.info.part_names.empty()) throw InputError(o.info.scene + ": the scene has no parts");
  if (runner == nullptr && (o.jobs == 1 || ShardSize(o.shard, o.info.iterations) == 1)) {
    throw RuntimeFailure("RunBench: no iteration runner for a single-process run");
  }
  EnsureDirectory(o.out_dir);
  const bool had_run = fs::exists(o.out_dir / "run.json");
  if (had_run && !o.resume) {
    throw InputError(
        o.out_dir.string() +
        ": holds a run already; pass --resume to continue it, or choose another --out");
  }
  RunLog done;
  if (o.resume && had_run) {
    const RunInfo before = ReadRunInfo(o.out_dir);
    const std::string diff = before.Difference(o.info);
    if (!diff.empty()) {
      throw InputError(o.out_dir.string() + "/run.json: --resume of a different run: " + diff);
    }
    done = Filter(GatherDone(o.out_dir), o.shard, o.info.iterations);
  }
  BenchOptions opts = o;
  const int shard_size = ShardSize(o.shard, o.info.iterations);
  if (opts.jobs > shard_size) {
    opts.jobs = shard_size;  // a worker per iteration at most
  }
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0 && static_cast<unsigned>(opts.jobs) > cores) {
    KITTWIN_LOG(kWarn, "--jobs " << opts.jobs << " is more than the " << cores
                                 << " cores of this machine: the workers share them");
  }
  try {
    WriteRunJson(o.out_dir, o.info, o.shard, opts.jobs);
  } catch (const RuntimeFailure& e) {  // an existing --out that cannot be written is bad input
    throw InputError("option --out: " + o.out_dir.string() + ": cannot write there (" +
                     e.what() + ")");
  }
  InterruptHandler interrupt;
  const int rc = opts.jobs == 1 ? RunSerial(opts, *runner, done, start)
                                : RunParallel(opts, done, start);
  return EndOfRun(opts, rc);
}

int MergeRuns(const std::vector<fs::path>& dirs, const fs::path& out, const MergeOptions& mo) {
  if (dirs.empty()) throw InputError("kittwin merge: give at least one run directory");
  std::error_code ec;
  if (!mo.force && fs::exists(out / "run.json", ec)) {
    // Re-merging into the same run's directory is fine; overwriting another run is not.
    const std::string diff = ReadRunInfo(out).Difference(ReadRunInfo(dirs[0]));
    if (!diff.empty()) {
      throw InputError("option --out: " + out.string() + " holds a different run (" + diff +
                       "); choose another --out, or pass --force to overwrite it");
    }
  }
  RunInfo info;
  RunLog all;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const RunInfo ri = ReadRunInfo(dirs[k]);
    if (k == 0) {
      info = ri;
    } else if (const std::string diff = info.Difference(ri); !diff.empty()) {
      throw InputError(dirs[k].string() + ": not a shard of the same run as " + dirs[0].string() +
                       ": " + diff);
    }
    (void)ReadShard(dirs[k]);
    RunLog part = ReadRunLog(dirs[k] / "attempts.jsonl");
    for (const auto& r : part.iterations) {
      if (all.HasIteration(r.iteration)) {
        throw InputError(dirs[k].string() + ": iteration " + std::to_string(r.iteration) +
                         " is also in an earlier directory (overlapping shards)");
      }
    }
    EnsureDirectory(out);
    CopyPictures(part, dirs[k], out);
    all.Absorb(part);
  }
  EnsureDirectory(out);
  WriteRunJson(out, info, Shard{}, 1);
  WriteRunLog(out / "attempts.jsonl", all);
  WriteResults(out, info, all, {-1.0, 1});
  int broken = 0;
  for (const auto& r : all.iterations) broken += r.broken ? 1 : 0;
  const int present = static_cast<int>(all.iterations.size());
  std::printf("kittwin merge: %zu directories into %s/report.md: %d of %d iterations present, "
              "%d broken\n",
              dirs.size(), out.c_str(), present, info.iterations, broken);
  if (present < info.iterations && !mo.partial) {
    std::fprintf(stderr,
                 "kittwin merge: %d of %d iterations missing: a shard is incomplete (resume it, "
                 "or pass --partial to accept the merge as it is)\n",
                 info.iterations - present, info.iterations);
    return kExitIncomplete;
  }
  return broken > 0 ? kExitBroken : 0;
}

}  // namespace kittwin::bench
