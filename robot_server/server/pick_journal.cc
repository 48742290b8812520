#include "robot_server/server/pick_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace handpick::robot {
namespace {

constexpr const char* kMagic = "handpick-pick-journal-v1";
constexpr int kLastPhase = static_cast<int>(HarvestPhase::kReturn);

// Writes all of `text` to `fd`; false on any failure.
bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// The rename is durable only once the directory entry is on disk too.
void SyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string FormatPickRecord(const PickRecord& record) {
  std::ostringstream out;
  out << kMagic << " pick " << record.pick_number << " phase " << static_cast<int>(record.phase)
      << " started_us " << record.started_time_us << " phase_us " << record.phase_time_us
      << " session " << record.session_id << " (" << HarvestPhaseName(record.phase) << ")\n";
  return out.str();
}

bool ParsePickRecord(const std::string& line, PickRecord* record) {
  std::istringstream in(line);
  std::string magic, pick, phase, started, phase_at;
  int phase_value = -1;
  PickRecord parsed;
  in >> magic >> pick >> parsed.pick_number >> phase >> phase_value >> started >>
      parsed.started_time_us >> phase_at >> parsed.phase_time_us;
  if (!in || magic != kMagic || pick != "pick" || phase != "phase" || started != "started_us" ||
      phase_at != "phase_us" || phase_value < 0 || phase_value > kLastPhase) {
    return false;
  }
  parsed.phase = static_cast<HarvestPhase>(phase_value);
  // The session was added later: a record without it still reads, with no session.
  std::string session;
  if (in >> session && session == "session" && !(in >> parsed.session_id)) parsed.session_id = 0;
  *record = parsed;
  return true;
}

PickJournal::PickJournal(const std::filesystem::path& state_dir, const std::string& robot_id)
    : path_(state_dir / ("pick-journal-" + robot_id + ".txt")),
      temp_path_(state_dir / ("pick-journal-" + robot_id + ".txt.tmp")) {
  std::error_code error;
  std::filesystem::create_directories(state_dir, error);
  if (error || !std::filesystem::is_directory(state_dir)) {
    throw std::runtime_error("state directory " + state_dir.string() + " cannot be created (" +
                             error.message() + "); pass a writable --state-dir");
  }
}

JournalRead PickJournal::Read(PickRecord* record) const {
  std::ifstream in(path_);
  if (!in) return JournalRead::kNone;
  std::string line;
  std::getline(in, line);
  return ParsePickRecord(line, record) ? JournalRead::kRecord : JournalRead::kUnreadable;
}

bool PickJournal::Write(const PickRecord& record) const {
  const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool written = WriteAll(fd, FormatPickRecord(record)) && ::fsync(fd) == 0;
  ::close(fd);
  if (!written || ::rename(temp_path_.c_str(), path_.c_str()) != 0) return false;
  SyncDirectory(path_.parent_path());
  return true;
}

}  // namespace handpick::robot
