// Run folders and output files never destroy what leggo did not create:
// every refusal leaves the path byte-for-byte as it was; a complete run is
// only ever replaced by another complete one; a publish cut short between
// its two renames is repaired by the next run. Checked on the file system
// itself (the ground truth), not through the code under test.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "leggo/io/owner_lock.hpp"
#include "leggo/io/output_file.hpp"
#include "leggo/io/run_folder.hpp"

namespace leggo::io {
namespace {

namespace fs = std::filesystem;

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("leggo_test_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // A finished run folder as leggo writes it; `tag` tells two apart.
  static void makeRun(const fs::path& p, bool complete, const std::string& tag) {
    fs::create_directories(p);
    write(p / ".leggo-run", "marker");
    write(p / "log.csv", "t\n" + tag + "\n");
    write(p / "metrics.json", std::string("{\"complete\": ") + (complete ? "true" : "false") + "}");
  }
  // What a finished RunFolder holds after a run wrote `tag` into it.
  static fs::path runInto(RunFolder& f, bool complete, const std::string& tag) {
    write(f.staging() / "log.csv", "t\n" + tag + "\n");
    write(f.staging() / "metrics.json", std::string("{\"complete\": ") + (complete ? "true" : "false") + "}");
    return f.publish(complete);
  }

  fs::path dir_;
};

TEST_F(RunFolderTest, RefusesARegularFileAndLeavesItAlone) {
  write(dir_ / "D", "precious");
  EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "D"), "precious");
  EXPECT_FALSE(fs::exists(dir_ / "D.partial"));
}

TEST_F(RunFolderTest, RefusesAFolderHoldingAnythingARunDoesNotWrite) {
  makeRun(dir_ / "D", true, "old");
  write(dir_ / "D" / "notes.txt", "mine");
  try {
    RunFolder f((dir_ / "D").string());
    ADD_FAILURE() << "accepted";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir_ / "D" / "notes.txt"), "mine");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nold\n");
}

TEST_F(RunFolderTest, RefusesAFolderWithoutMarkerOrMetrics) {
  fs::create_directories(dir_ / "D");
  write(dir_ / "D" / "log.csv", "somebody's log");
  EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "somebody's log");
}

TEST_F(RunFolderTest, RefusesForeignStagingAndOldSiblings) {
  fs::create_directories(dir_ / "D.partial");
  write(dir_ / "D.partial" / "thesis.tex", "mine");
  EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "D.partial" / "thesis.tex"), "mine");
  write(dir_ / "E.old", "mine too");
  EXPECT_THROW(RunFolder((dir_ / "E").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "E.old"), "mine too");
}

TEST_F(RunFolderTest, RefusesASymbolicLinkToARunFolder) {
  makeRun(dir_ / "real", true, "old");
  fs::create_directory_symlink(dir_ / "real", dir_ / "D");
  EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "real" / "log.csv"), "t\nold\n");
}

TEST_F(RunFolderTest, RefusesPathsThatNameNoFolder) {
  for (const std::string bad : {"", ".", "..", "/", "x/.."}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(RunFolder{bad}, OutputRefused);
  }
}

TEST_F(RunFolderTest, TrailingSlashNamesTheFolder) {
  RunFolder f((dir_ / "D").string() + "/");
  EXPECT_EQ(f.target(), dir_ / "D");
  EXPECT_EQ(f.staging(), fs::path((dir_ / "D").string() + ".partial"));
  EXPECT_EQ(runInto(f, true, "new"), dir_ / "D");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nnew\n");
  EXPECT_FALSE(fs::exists(f.staging()));
}

TEST_F(RunFolderTest, AnEmptyFolderIsUsed) {
  fs::create_directories(dir_ / "D");
  RunFolder f((dir_ / "D").string());
  runInto(f, true, "new");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nnew\n");
  EXPECT_TRUE(fs::exists(dir_ / "D" / ".leggo-run"));
}

TEST_F(RunFolderTest, ACompleteRunReplacesACompleteRunWhole) {
  makeRun(dir_ / "D", true, "old");
  write(dir_ / "D" / "video.mp4", "old video");
  RunFolder f((dir_ / "D").string());
  EXPECT_EQ(runInto(f, true, "new"), dir_ / "D");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nnew\n");
  EXPECT_FALSE(fs::exists(dir_ / "D" / "video.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "D.partial"));
  EXPECT_FALSE(fs::exists(dir_ / "D.old"));
}

TEST_F(RunFolderTest, AnInterruptedRunNeverReplacesACompleteOne) {
  makeRun(dir_ / "D", true, "old");
  fs::path where;
  {
    RunFolder f((dir_ / "D").string());
    where = runInto(f, false, "cut short");
  }
  EXPECT_EQ(where, fs::path((dir_ / "D").string() + ".partial"));
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nold\n");
  EXPECT_EQ(read(where / "log.csv"), "t\ncut short\n");
  // The next run clears that partial run, says so, and publishes.
  RunFolder next((dir_ / "D").string());
  ASSERT_EQ(next.notes().size(), 1u);
  EXPECT_NE(next.notes()[0].find("unfinished run"), std::string::npos);
  runInto(next, true, "new");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nnew\n");
}

TEST_F(RunFolderTest, AnInterruptedRunReplacesAnIncompleteOne) {
  makeRun(dir_ / "D", false, "old, also cut short");
  RunFolder f((dir_ / "D").string());
  EXPECT_EQ(runInto(f, false, "cut short"), dir_ / "D");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\ncut short\n");
}

TEST_F(RunFolderTest, AKillBetweenTheTwoRenamesRestoresThePreviousRun) {
  // target -> target.old done, staging -> target not: an unfinished new run.
  makeRun(dir_ / "D.old", true, "previous");
  makeRun(dir_ / "D.partial", false, "unfinished");
  RunFolder f((dir_ / "D").string());
  ASSERT_FALSE(f.notes().empty());
  EXPECT_NE(f.notes()[0].find("restored"), std::string::npos);
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nprevious\n");
  EXPECT_FALSE(fs::exists(dir_ / "D.old"));
  f.discard();
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nprevious\n");
}

TEST_F(RunFolderTest, AKillBetweenTheTwoRenamesFinishesACompleteNewRun) {
  makeRun(dir_ / "D.old", true, "previous");
  makeRun(dir_ / "D.partial", true, "finished");
  RunFolder f((dir_ / "D").string());
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nfinished\n");
  EXPECT_FALSE(fs::exists(dir_ / "D.old"));
}

TEST_F(RunFolderTest, ALeftoverOldBesideTheTargetIsRemoved) {
  makeRun(dir_ / "D", true, "current");
  makeRun(dir_ / "D.old", true, "superseded");
  RunFolder f((dir_ / "D").string());
  EXPECT_FALSE(fs::exists(dir_ / "D.old"));
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\ncurrent\n");
}

TEST_F(RunFolderTest, ATargetThatChangesDuringTheRunIsNotReplaced) {
  RunFolder f((dir_ / "D").string());
  write(dir_ / "D", "made meanwhile");
  EXPECT_THROW(runInto(f, true, "new"), OutputRefused);
  EXPECT_EQ(read(dir_ / "D"), "made meanwhile");
  EXPECT_EQ(read(f.staging() / "log.csv"), "t\nnew\n");
}

TEST(PlainNames, OnlySinglePathComponents) {
  for (const char* ok : {"flat_tripod", "sweep_v1.20", "a-b+c"}) EXPECT_TRUE(isPlainName(ok)) << ok;
  for (const char* bad : {"", ".", "..", "../victim", "a/b", ".hidden", "a b", "/abs", "x\\y"}) {
    EXPECT_FALSE(isPlainName(bad)) << bad;
  }
  EXPECT_FALSE(isPlainName(std::string(129, 'a')));
}

// One run per folder (a Slurm task re-submitted while the first still runs):
// the second RunFolder is refused before it touches anything, and says who
// holds the folder.
TEST_F(RunFolderTest, ASecondRunIntoTheSameFolderIsRefusedNamingTheFirst) {
  makeRun(dir_ / "D", true, "previous");
  RunFolder first((dir_ / "D").string());
  write(first.staging() / "log.csv", "t\nfirst\n");
  try {
    RunFolder second((dir_ / "D").string());
    ADD_FAILURE() << "a second RunFolder on a locked target was not refused";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("PID " + std::to_string(::getpid())), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leggo run"), std::string::npos) << e.what();
  }
  // The refusal changed nothing of the first run's.
  EXPECT_EQ(read(first.staging() / "log.csv"), "t\nfirst\n");
  EXPECT_EQ(read(dir_ / "D" / "log.csv"), "t\nprevious\n");
  EXPECT_EQ(runInto(first, true, "first"), dir_ / "D");
}

TEST_F(RunFolderTest, TheLockIsHeldUntilTheRunIsPublishedAndThenRemoved) {
  const fs::path lock = FolderLock::lockPath(dir_ / "D");
  EXPECT_EQ(lock, dir_ / ".D.lock");
  {
    RunFolder f((dir_ / "D/").string());  // a trailing slash names the same folder and lock
    EXPECT_TRUE(fs::is_regular_file(lock));
    runInto(f, true, "one");
    EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);  // published, but not yet let go
  }
  EXPECT_FALSE(fs::exists(lock));
  RunFolder again((dir_ / "D").string());
  EXPECT_TRUE(again.notes().empty());  // nothing stale to take over
}

// A holder killed with -9 leaves its lock file (the kernel drops the lock
// itself): the next run takes it over and says so.
TEST_F(RunFolderTest, ALockLeftByAKilledRunIsTakenOverAndSaidSo) {
  // The child says on a pipe when its RunFolder is whole (lock held, staging
  // folder made): killed any earlier, it would leave no staging folder, and
  // on a loaded machine the lock's PID line alone came too early (CI, stop 47).
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    RunFolder held((dir_ / "D").string());
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) std::_Exit(1);
    ::pause();
    std::_Exit(0);
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1) << "the child could not open its run folder";
  ::close(ready[0]);
  const fs::path lock = FolderLock::lockPath(dir_ / "D");
  try {
    RunFolder refused((dir_ / "D").string());
    ADD_FAILURE() << "the child's lock did not hold";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find("PID " + std::to_string(child)), std::string::npos) << e.what();
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(fs::exists(lock));  // left behind: the child had no chance to remove it
  RunFolder taken((dir_ / "D").string());
  // Two notes: the lock taken over, and the child's unfinished staging folder removed.
  ASSERT_EQ(taken.notes().size(), 2u);
  EXPECT_NE(taken.notes()[0].find("took over"), std::string::npos) << taken.notes()[0];
  EXPECT_NE(taken.notes()[0].find("PID " + std::to_string(child)), std::string::npos) << taken.notes()[0];
  EXPECT_NE(taken.notes()[1].find("unfinished run"), std::string::npos) << taken.notes()[1];
}

TEST_F(RunFolderTest, ALockPathThatIsNotARegularFileIsRefusedAndLeftAlone) {
  fs::create_directories(dir_ / ".D.lock" / "inside");
  EXPECT_THROW(RunFolder((dir_ / "D").string()), OutputRefused);
  EXPECT_TRUE(fs::is_directory(dir_ / ".D.lock" / "inside"));
  write(dir_ / "elsewhere", "mine");
  fs::create_symlink(dir_ / "elsewhere", dir_ / ".E.lock");
  EXPECT_THROW(RunFolder((dir_ / "E").string()), OutputRefused);
  EXPECT_EQ(read(dir_ / "elsewhere"), "mine");
  EXPECT_FALSE(fs::exists(dir_ / "D.partial"));
  EXPECT_FALSE(fs::exists(dir_ / "E.partial"));
}

class OutputFileTest : public RunFolderTest {};

TEST_F(OutputFileTest, ReplacesOnlyRegularFiles) {
  write(dir_ / "target", "keep");
  fs::create_symlink(dir_ / "target", dir_ / "link");
  fs::create_directories(dir_ / "folder");
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  for (const char* name : {"link", "folder", "fifo"}) {
    SCOPED_TRACE(name);
    EXPECT_THROW(writeFileAtomically(dir_ / name, "new", "--out"), OutputRefused);
    EXPECT_THROW(AtomicOutputFile(dir_ / name, "--out"), OutputRefused);
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(read(dir_ / "target"), "keep");
  EXPECT_THROW(writeFileAtomically("/dev/null", "x", "--csv"), OutputRefused);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  writeFileAtomically(dir_ / "target", "new", "--out");
  EXPECT_EQ(read(dir_ / "target"), "new");
  // Nothing is left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 4);
}

TEST_F(OutputFileTest, AnUncommittedStreamLeavesTheTargetAndNoTemporary) {
  write(dir_ / "target", "keep");
  {
    AtomicOutputFile f(dir_ / "target", "--csv");
    f.stream() << "half";
  }
  EXPECT_EQ(read(dir_ / "target"), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  AtomicOutputFile g(dir_ / "target", "--csv");
  g.stream() << "whole";
  g.commit();
  EXPECT_EQ(read(dir_ / "target"), "whole");
}

TEST_F(OutputFileTest, NewFilesAreNeverOverwritten) {
  write(dir_ / "x", "first");
  EXPECT_THROW(writeNewFile(dir_ / "x", "second"), OutputError);
  EXPECT_EQ(read(dir_ / "x"), "first");
}

}  // namespace
}  // namespace leggo::io
