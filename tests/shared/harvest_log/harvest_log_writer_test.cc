#include "shared/harvest_log/harvest_log_writer.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/shared/harvest_log/harvest_log_fixture.h"

namespace handpick::harvest_log {
namespace {

std::int64_t Now() { return 1'800'000'000'000'000; }

// Picks of the last day (the retention keeps them).
PickRow Pick(std::uint32_t number) {
  PickRow p;
  std::strcpy(p.robot_id.data(), "arm1");
  p.session_id = 5;
  p.pick_number = number;
  p.start_us = Now() - 86'400'000'000 + 1'000'000 * static_cast<std::int64_t>(number);
  p.end_us = p.start_us + 500'000;
  std::strcpy(p.outcome.data(), "OUTCOME_COMPLETED");
  return p;
}

using HarvestLogWriterTest = HarvestLogFixture;

TEST_F(HarvestLogWriterTest, EveryRowPutIsCommittedByFlush) {
  {
    HarvestLogWriter writer(File(), {}, Now);
    for (std::uint32_t n = 1; n <= 500; ++n) {
      writer.Put(Pick(n));
      if (n % 100 == 0) writer.Flush();  // more than the ring holds in all, in bursts
    }
    writer.Flush();
    EXPECT_EQ(writer.written(), 500u);
    EXPECT_EQ(writer.dropped(), 0u);
  }
  const HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
  EXPECT_EQ(db.Picks({}).size(), 500u);
}

TEST_F(HarvestLogWriterTest, ADamagedLogIsMovedAsideAndANewOneStarted) {
  std::ofstream(File()) << std::string(4096, 'z');
  {
    HarvestLogWriter writer(File(), {}, Now);
    writer.Put(Pick(1));
    writer.Flush();
    EXPECT_EQ(writer.written(), 1u);
  }
  const auto aside = File().string() + ".damaged-" + std::to_string(Now() / 1'000'000);
  ASSERT_TRUE(std::filesystem::exists(aside)) << "the damaged file was not kept";
  EXPECT_EQ(std::filesystem::file_size(aside), 4096u);
  const HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
  EXPECT_EQ(db.Picks({}).size(), 1u);
}

TEST_F(HarvestLogWriterTest, ALogThatCannotBeOpenedDropsRowsAndCountsThem) {
  HarvestLogWriter writer(dir_ / "missing-folder" / "log.sqlite", {}, Now);
  writer.Put(Pick(1));
  writer.Flush();
  EXPECT_EQ(writer.written(), 0u);
  EXPECT_EQ(writer.dropped(), 1u);
}

// Another connection holds the write lock past the busy timeout (5 s): the first write fails,
// its rows are kept and retried, and every row lands once the lock is gone. (Before, CI lost
// rows this way with "not an error while writing 2 rows (2 rows lost)".)
TEST_F(HarvestLogWriterTest, AWriteThatFailsIsRetriedAndNothingIsLost) {
  HarvestLogWriter writer(File(), {}, Now);
  writer.Put(Pick(1));
  writer.Flush();  // the file exists with its schema
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(File().c_str(), &other), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  for (std::uint32_t n = 2; n <= 40; ++n) writer.Put(Pick(n));
  std::this_thread::sleep_for(std::chrono::milliseconds(6'500));  // past one busy timeout
  EXPECT_EQ(writer.written(), 1u) << "the write got through the exclusive lock";
  ASSERT_EQ(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(other);
  writer.Flush();
  EXPECT_EQ(writer.written(), 40u);
  EXPECT_EQ(writer.dropped(), 0u);
  const HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
  EXPECT_EQ(db.Picks({}).size(), 40u);
}

// A kill -9 at any moment loses at most what was not committed: a child writes picks through
// the writer and reports each commit on a pipe; after each of 60 kills at spread moments, the
// log passes SQLite's integrity check and holds every pick reported committed.
TEST_F(HarvestLogWriterTest, AKillAtAnyMomentKeepsEveryCommittedPickAndAnIntactFile) {
  std::uint32_t next = 1;
  for (int kill = 0; kill < 60; ++kill) {
    int report[2];
    ASSERT_EQ(::pipe(report), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(report[0]);
      HarvestLogWriter writer(File(), {}, Now);
      for (std::uint32_t n = next;; ++n) {
        writer.Put(Pick(n));
        writer.Flush();
        if (::write(report[1], &n, sizeof n) != sizeof n) ::_exit(1);
      }
    }
    ::close(report[1]);
    ::usleep(static_cast<useconds_t>(20'000 + (kill * 7'919) % 60'000));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    std::uint32_t committed = 0;
    for (std::uint32_t n = 0; ::read(report[0], &n, sizeof n) == sizeof n;) committed = n;
    ::close(report[0]);

    if (committed == 0 && next == 1) {
      // Killed before its first commit: the file may not even have its schema yet.
      HarvestLogDb(File()).IntegrityCheck();
    }
    const HarvestLogDb db(File(), HarvestLogDb::Mode::kReadOnly);
    ASSERT_EQ(db.IntegrityCheck(), "ok") << "after kill " << kill;
    const auto picks = db.Picks({});
    if (committed > 0) {
      ASSERT_GE(picks.size(), committed) << "kill " << kill << " lost a committed pick";
    }
    next = static_cast<std::uint32_t>(picks.size()) + 1;
  }
  EXPECT_GT(next, 60u) << "the children hardly wrote anything; the test saw little";
}

}  // namespace
}  // namespace handpick::harvest_log
