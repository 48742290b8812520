// The crash-safe pick journal and its writer thread: what a restarted robot server reads.
#include "robot_server/server/pick_journal.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>

#include "robot_server/server/journal_writer.h"

namespace handpick::robot {
namespace {

class PickJournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("handpick-journal-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
};

TEST_F(PickJournalTest, AFreshDirectoryHasNoRecordAndIsCreated) {
  const PickJournal journal(dir_ / "nested", "arm7");
  PickRecord record;
  EXPECT_EQ(journal.Read(&record), JournalRead::kNone);
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "nested"));
  EXPECT_EQ(journal.path().filename(), "pick-journal-arm7.txt");
}

TEST_F(PickJournalTest, AWrittenRecordReadsBackAndNoTempFileStays) {
  const PickJournal journal(dir_, "arm1");
  const PickRecord written{4, HarvestPhase::kToBasket, 1'700'000'000'000'000,
                           1'700'000'000'500'000};
  ASSERT_TRUE(journal.Write(written));
  PickRecord read;
  ASSERT_EQ(journal.Read(&read), JournalRead::kRecord);
  EXPECT_EQ(read, written);
  EXPECT_TRUE(read.in_progress());
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1) << "the temporary file of the atomic replace was left behind";
}

// A kill at any instant of a write loses nothing: a child process writes the records of a
// pick's phases in a loop and is SIGKILLed at 200 different moments; every time, the journal
// reads back as one complete record that was written (never torn, never missing).
TEST_F(PickJournalTest, AKillAtAnyMomentOfAWriteLeavesOneCompleteRecord) {
  const PickJournal journal(dir_, "arm1");
  ASSERT_TRUE(journal.Write({1, HarvestPhase::kIdle, 0, 1}));
  for (int kill = 0; kill < 200; ++kill) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (std::uint32_t n = 1;; ++n) {
        const auto phase = static_cast<HarvestPhase>(n % 8);
        (void)journal.Write({n, phase, 1'000 + n, 2'000 + n, 7});
      }
    }
    ::usleep(static_cast<useconds_t>(200 + (kill * 397) % 3'000));  // spread over a write
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    PickRecord read;
    ASSERT_EQ(journal.Read(&read), JournalRead::kRecord) << "torn journal after kill " << kill;
    const bool first = read.pick_number == 1 && read.phase == HarvestPhase::kIdle;
    EXPECT_TRUE(first || (read.started_time_us == 1'000 + read.pick_number &&
                          read.phase == static_cast<HarvestPhase>(read.pick_number % 8) &&
                          read.session_id == 7))
        << "kill " << kill << " left a record nobody wrote: " << FormatPickRecord(read);
  }
}

TEST_F(PickJournalTest, EachRobotIdHasItsOwnJournal) {
  const PickJournal left(dir_, "left"), right(dir_, "right");
  ASSERT_TRUE(left.Write({1, HarvestPhase::kCut, 1, 2}));
  PickRecord record;
  EXPECT_EQ(right.Read(&record), JournalRead::kNone);
}

TEST_F(PickJournalTest, AGarbledFileIsUnreadableNotMistakenForIdle) {
  const PickJournal journal(dir_, "arm1");
  std::ofstream(journal.path())
      << "handpick-pick-journal-v1 pick 3 phase 99 started_us 1 phase_us 2\n";
  PickRecord record;
  EXPECT_EQ(journal.Read(&record), JournalRead::kUnreadable);
  std::ofstream(journal.path()) << "";
  EXPECT_EQ(journal.Read(&record), JournalRead::kUnreadable);
}

TEST_F(PickJournalTest, FormatAndParseRoundTripEveryPhase) {
  for (int phase = 0; phase <= static_cast<int>(HarvestPhase::kReturn); ++phase) {
    const PickRecord record{7, static_cast<HarvestPhase>(phase), 10, 20};
    PickRecord parsed;
    ASSERT_TRUE(ParsePickRecord(FormatPickRecord(record), &parsed)) << FormatPickRecord(record);
    EXPECT_EQ(parsed, record);
  }
  PickRecord parsed;
  EXPECT_FALSE(ParsePickRecord("pick 3 phase 1", &parsed));
  EXPECT_FALSE(
      ParsePickRecord("handpick-pick-journal-v1 pick x phase 1 started_us 1 phase_us 2", &parsed));
}

TEST_F(PickJournalTest, TheWriterThreadMakesTheNewestPostDurable) {
  const PickJournal journal(dir_, "arm1");
  JournalWriter writer(journal);
  for (std::uint32_t pick = 1; pick <= 20; ++pick) {
    while (!writer.TryPost({pick, HarvestPhase::kGrip, pick, pick})) {
    }
  }
  writer.Flush();
  PickRecord record;
  ASSERT_EQ(journal.Read(&record), JournalRead::kRecord);
  EXPECT_EQ(record.pick_number, 20u);
  EXPECT_GE(writer.written(), 1u);
  EXPECT_EQ(writer.failures(), 0u);
}

TEST_F(PickJournalTest, TheWriterCountsAFailedWrite) {
  const PickJournal journal(dir_, "arm1");
  std::filesystem::remove_all(dir_);  // the directory vanished under the running robot
  JournalWriter writer(journal);
  ASSERT_TRUE(writer.TryPost({1, HarvestPhase::kCut, 1, 1}));
  writer.Flush();
  EXPECT_EQ(writer.failures(), 1u);
}

}  // namespace
}  // namespace handpick::robot
