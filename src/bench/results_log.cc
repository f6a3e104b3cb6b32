#include "bench/results_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::bench {

void RunLog::Sort() {
  std::stable_sort(iterations.begin(), iterations.end(),
                   [](const auto& a, const auto& b) { return a.iteration < b.iteration; });
  std::stable_sort(attempts.begin(), attempts.end(), [](const auto& a, const auto& b) {
    return a.iteration != b.iteration ? a.iteration < b.iteration : a.order < b.order;
  });
}

bool RunLog::HasIteration(int iteration) const {
  for (const auto& r : iterations) {
    if (r.iteration == iteration) return true;
  }
  return false;
}

void RunLog::Absorb(const RunLog& other) {
  std::set<int> have;
  for (const auto& r : iterations) have.insert(r.iteration);
  std::set<int> added;
  for (const auto& r : other.iterations) {
    if (have.count(r.iteration) || added.count(r.iteration)) continue;
    iterations.push_back(r);
    added.insert(r.iteration);
  }
  for (const auto& a : other.attempts) {
    if (added.count(a.iteration)) attempts.push_back(a);
  }
  Sort();
}

RunLog ReadRunLog(const std::filesystem::path& path) {
  RunLog log;
  std::ifstream in(path);
  if (!in) return log;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // A line with no newline at the end of the file may be torn by a kill: it is dropped if it
  // does not parse. Any other bad line is an error.
  const std::string text = ReadTextFile(path);
  const bool last_complete = !text.empty() && text.back() == '\n';
  std::map<int, std::vector<AttemptRecord>> pending;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::string where = path.string() + ": line " + std::to_string(i + 1);
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      if (i + 1 == lines.size() && !last_complete) break;
      throw InputError(where + ": not valid JSON");
    }
    const std::string type = j.value("type", "");
    if (type == "attempt") {
      AttemptRecord a = AttemptFromJson(j, where);
      pending[a.iteration].push_back(a);
    } else if (type == "iteration") {
      IterationRecord r = IterationFromJson(j, where);
      if (log.HasIteration(r.iteration)) {
        throw InputError(where + ": iteration " + std::to_string(r.iteration) + " appears twice");
      }
      log.iterations.push_back(r);
      for (auto& a : pending[r.iteration]) log.attempts.push_back(a);
      pending.erase(r.iteration);
    } else {
      throw InputError(where + ": key 'type' must be \"attempt\" or \"iteration\"");
    }
  }
  log.Sort();
  return log;
}

void WriteRunLog(const std::filesystem::path& path, const RunLog& log) {
  std::ostringstream ss;
  size_t k = 0;
  for (const auto& r : log.iterations) {
    while (k < log.attempts.size() && log.attempts[k].iteration < r.iteration) ++k;
    for (; k < log.attempts.size() && log.attempts[k].iteration == r.iteration; ++k) {
      ss << ToJson(log.attempts[k]).dump() << '\n';
    }
    ss << ToJson(r).dump() << '\n';
  }
  WriteFileAtomic(path, ss.str());
}

RunLogWriter::RunLogWriter(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw RuntimeFailure(path.string() + ": cannot open for append: " + std::strerror(errno));
  }
}

RunLogWriter::~RunLogWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RunLogWriter::Append(const AttemptRecord& a) { AppendLine(ToJson(a).dump() + "\n"); }
void RunLogWriter::Append(const IterationRecord& r) { AppendLine(ToJson(r).dump() + "\n"); }

void RunLogWriter::AppendLine(const std::string& line) {
  const char* p = line.data();
  size_t left = line.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw RuntimeFailure(path_.string() + ": write failed: " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
}

}  // namespace kittwin::bench
