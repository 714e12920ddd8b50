// The notes of where an unfinished run's outputs went, and the signal path: temporaries
// registered in TempFileSlots are kept as .partial or removed, and the line names the kept ones.
#include "engine/core/unfinished_outputs.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace sar {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("sar_unfinished_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(UnfinishedOutputs, TheNoteListsEachKeptFileOnce) {
  clear_unfinished_outputs();
  EXPECT_EQ(unfinished_outputs_note(), "");
  note_unfinished("a.csv", "a.csv.partial");
  note_unfinished("b.ckpt", "b.ckpt.partial");
  note_unfinished("a.csv", "a.csv.partial");
  note_unfinished("", "ignored");
  EXPECT_EQ(unfinished_outputs_note(),
            "; nothing was replaced: what the run wrote is in a.csv.partial, b.ckpt.partial");
  clear_unfinished_outputs();
  EXPECT_TRUE(unfinished_outputs().empty());
}

TEST(UnfinishedOutputs, PartialPathIsTheTargetWithASuffix) {
  EXPECT_EQ(partial_path("out/run.csv"), "out/run.csv.partial");
}

// The handler's work, in a child process (it writes to stderr and renames files).
TEST(UnfinishedOutputs, ASignalKeepsRegisteredRowsAndRemovesOneShotTemporaries) {
  const std::string dir = fresh_dir("signal");
  write(dir + "/log.csv", "the user's");
  write(dir + "/log.csv.tmp.1", "rows so far");
  write(dir + "/frame.png.tmp.1", "half a png");
  const std::string err = dir + "/stderr.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    const TempFileSlot rows(dir + "/log.csv.tmp.1", dir + "/log.csv.partial");
    const TempFileSlot png(dir + "/frame.png.tmp.1", "");
    const TempFileSlot released(dir + "/gone.tmp.1", dir + "/gone.partial");
    TempFileSlot(dir + "/other.tmp", "").release();
    settle_temp_files_after_signal(SIGINT);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(read(dir + "/log.csv"), "the user's");
  EXPECT_EQ(read(dir + "/log.csv.partial"), "rows so far");
  EXPECT_FALSE(fs::exists(dir + "/log.csv.tmp.1"));
  EXPECT_FALSE(fs::exists(dir + "/frame.png.tmp.1"));
  EXPECT_EQ(read(err), "interrupted (SIGINT); nothing was replaced: what the run wrote is in " +
                           dir + "/log.csv.partial\n");
}

TEST(UnfinishedOutputs, ASlotWhoseTemporaryIsItsKeptNameIsNamedNotMoved) {
  const std::string dir = fresh_dir("staged");
  fs::create_directories(dir + "/frames.partial");
  const std::string err = dir + "/stderr.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    const TempFileSlot staged(dir + "/frames.partial", dir + "/frames.partial");
    settle_temp_files_after_signal(SIGTERM);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(fs::is_directory(dir + "/frames.partial"));
  EXPECT_EQ(read(err), "interrupted (SIGTERM); nothing was replaced: what the run wrote is in " +
                           dir + "/frames.partial\n");
}

}  // namespace
}  // namespace sar
