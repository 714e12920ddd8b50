// AtomicFile: nothing appears under the target's name until commit(), an abandoned write leaves
// the old file and no temporary behind (or, for a run's log, keeps what it wrote as .partial),
// and I/O errors are RuntimeFailures naming the path. StagedDirectory: a run's frames replace
// same-named files only when it succeeds.
#include "engine/core/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"

namespace sar {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty directory for one test.
std::string fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("sar_atomic_file_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

int entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, TheTargetAppearsOnlyOnCommitWithEveryByte) {
  const std::string dir = fresh_dir("commit");
  const std::string path = dir + "/out.bin";
  const std::string bytes("binary\0data\xff", 12);
  {
    AtomicFile f(path);
    ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), f.stream()), bytes.size());
    EXPECT_FALSE(fs::exists(path)) << "visible before commit";
    EXPECT_TRUE(fs::exists(path + ".tmp." + std::to_string(::getpid())));
    f.commit();
  }
  EXPECT_EQ(read_bytes(path), bytes);
  EXPECT_EQ(entries(dir), 1) << "the temporary is gone";
}

TEST(AtomicFile, AnUncommittedWriteLeavesTheOldFileAndNoTemporary) {
  const std::string dir = fresh_dir("abandon");
  const std::string path = dir + "/checkpoint";
  write_file_atomic(path, "good");
  {
    AtomicFile f(path);
    std::fputs("half-writ", f.stream());
  }  // destroyed without commit, as when an exception unwinds a writer
  EXPECT_EQ(read_bytes(path), "good");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicFile, WriteFileAtomicReplacesAnExistingFile) {
  const std::string dir = fresh_dir("replace");
  const std::string path = dir + "/runs.csv";
  write_file_atomic(path, "a much longer first version\n");
  write_file_atomic(path, "second\n");
  EXPECT_EQ(read_bytes(path), "second\n");
  write_file_atomic(path, "");
  EXPECT_EQ(fs::file_size(path), 0u);
}

TEST(AtomicFile, AMissingDirectoryIsARuntimeFailureNamingThePath) {
  const std::string path = fresh_dir("missing") + "/no/such/dir/file";
  try {
    write_file_atomic(path, "x");
    FAIL() << "no error";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(AtomicFile, ARenameOntoADirectoryFailsAndCleansUp) {
  const std::string dir = fresh_dir("rename");
  const std::string path = dir + "/taken";
  fs::create_directories(path + "/inside");  // a non-empty directory cannot be replaced
  try {
    write_file_atomic(path, "x");
    FAIL() << "no error";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(entries(dir), 1) << "the temporary was removed";
}

TEST(AtomicFile, AFullDiskIsARuntimeFailureAndTheOldFileSurvives) {
  // /dev/full accepts the open and fails every flush with ENOSPC; the rename never happens.
  std::FILE* probe = std::fopen("/dev/full", "wb");
  if (probe == nullptr) GTEST_SKIP() << "no writable /dev/full";
  std::fclose(probe);
  const std::string dir = fresh_dir("full");
  const std::string path = dir + "/state";
  write_file_atomic(path, "old");
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  fs::create_symlink("/dev/full", temp);
  AtomicFile f(path);  // fopen("wb") of the link opens /dev/full
  std::fputs("new", f.stream());
  EXPECT_THROW(f.commit(), RuntimeFailure);
  EXPECT_EQ(read_bytes(path), "old");
  EXPECT_FALSE(fs::exists(temp)) << "removed after the failure";
}

TEST(AtomicFile, AnUnfinishedKeptFileLeavesTheTargetAndKeepsItsBytesAsPartial) {
  clear_unfinished_outputs();
  const std::string dir = fresh_dir("keep");
  const std::string path = dir + "/train.csv";
  write_file_atomic(path, "the user's rows\n");
  {
    AtomicFile f(path, IfUnfinished::keep);
    std::fputs("header\nrow 1\n", f.stream());
  }  // an error unwinds the run
  EXPECT_EQ(read_bytes(path), "the user's rows\n");
  EXPECT_EQ(read_bytes(path + ".partial"), "header\nrow 1\n");
  EXPECT_EQ(entries(dir), 2) << "no temporary is left";
  EXPECT_EQ(unfinished_outputs(), std::vector<std::string>{path + ".partial"});
  EXPECT_EQ(unfinished_outputs_note(),
            "; nothing was replaced: what the run wrote is in " + path + ".partial");
  clear_unfinished_outputs();
}

TEST(AtomicFile, AKeptFileThatIsCommittedLeavesNoPartial) {
  clear_unfinished_outputs();
  const std::string dir = fresh_dir("keep_commit");
  const std::string path = dir + "/eval.csv";
  {
    AtomicFile f(path, IfUnfinished::keep);
    std::fputs("rows", f.stream());
    f.commit();
  }
  EXPECT_EQ(read_bytes(path), "rows");
  EXPECT_EQ(entries(dir), 1);
  EXPECT_TRUE(unfinished_outputs().empty());
}

TEST(AtomicFile, KeepPartialReturnsWhereTheBytesWent) {
  clear_unfinished_outputs();
  const std::string dir = fresh_dir("keep_now");
  const std::string path = dir + "/log.csv";
  AtomicFile f(path, IfUnfinished::keep);
  std::fputs("so far", f.stream());
  EXPECT_EQ(f.keep_partial(), path + ".partial");
  EXPECT_EQ(f.keep_partial(), "") << "only once";
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(read_bytes(path + ".partial"), "so far");
  clear_unfinished_outputs();
}

TEST(StagedDirectory, FramesReachTheDirectoryOnlyOnCommit) {
  const std::string dir = fresh_dir("staged_commit") + "/frames";
  fs::create_directories(dir);
  write_file_atomic(dir + "/step_000001_rgb.png", "old frame");
  write_file_atomic(dir + "/mine.txt", "the user's");
  {
    StagedDirectory frames(dir + "/");  // a trailing separator names the same directory
    EXPECT_EQ(frames.staging(), dir + ".partial");
    write_file_atomic(frames.path("step_000001_rgb.png"), "new frame");
    write_file_atomic(frames.path("step_000002_rgb.png"), "second");
    EXPECT_EQ(read_bytes(dir + "/step_000001_rgb.png"), "old frame") << "replaced before commit";
    frames.commit();
  }
  EXPECT_EQ(read_bytes(dir + "/step_000001_rgb.png"), "new frame");
  EXPECT_EQ(read_bytes(dir + "/step_000002_rgb.png"), "second");
  EXPECT_EQ(read_bytes(dir + "/mine.txt"), "the user's");
  EXPECT_FALSE(fs::exists(dir + ".partial")) << "the staging directory is removed";
}

TEST(StagedDirectory, AnUnfinishedRunLeavesTheDirectoryAndKeepsItsFramesBesideIt) {
  clear_unfinished_outputs();
  const std::string dir = fresh_dir("staged_fail") + "/frames";
  fs::create_directories(dir);
  write_file_atomic(dir + "/step_000001_rgb.png", "old frame");
  {
    StagedDirectory frames(dir);
    write_file_atomic(frames.path("step_000001_rgb.png"), "new frame");
  }  // the run failed
  EXPECT_EQ(read_bytes(dir + "/step_000001_rgb.png"), "old frame");
  EXPECT_EQ(read_bytes(dir + ".partial/step_000001_rgb.png"), "new frame");
  EXPECT_EQ(unfinished_outputs(), std::vector<std::string>{dir + ".partial/"});
  clear_unfinished_outputs();
}

TEST(StagedDirectory, ARunThatWroteNothingLeavesNoStagingDirectory) {
  clear_unfinished_outputs();
  const std::string dir = fresh_dir("staged_empty") + "/frames";
  { StagedDirectory frames(dir); }
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_FALSE(fs::exists(dir + ".partial"));
  EXPECT_TRUE(unfinished_outputs().empty());
}

TEST(StagedDirectory, AStagingDirectoryWithAnEarlierRunsFilesIsNotRemoved) {
  const std::string dir = fresh_dir("staged_stale") + "/frames";
  fs::create_directories(dir + ".partial");
  write_file_atomic(dir + ".partial/step_000009_rgb.png", "an earlier failed run's");
  {
    StagedDirectory frames(dir);
    write_file_atomic(frames.path("step_000001_rgb.png"), "new");
    frames.commit();
  }
  EXPECT_EQ(read_bytes(dir + "/step_000001_rgb.png"), "new");
  EXPECT_EQ(read_bytes(dir + ".partial/step_000009_rgb.png"), "an earlier failed run's");
}

}  // namespace
}  // namespace sar
