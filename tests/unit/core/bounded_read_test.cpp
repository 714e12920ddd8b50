// Reading inputs: what is not a regular file is refused before it can block, and each reason a
// path cannot be read is named; a read never goes past its limit.
#include "engine/core/bounded_read.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/support/error_message.h"

namespace sar {
namespace {

namespace fs = std::filesystem;

class BoundedRead : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sar_bounded_read_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string error_of(const std::string& p) {
    return test::error_message_of([&] { open_input_file(p, "world"); }, p);
  }
  fs::path dir_;
};

TEST_F(BoundedRead, ARegularFileOpensAndReadsUpToTheLimit) {
  std::ofstream(path("w.yaml")) << "0123456789";
  const InputFile f = open_input_file(path("w.yaml"), "world");
  std::string out;
  ASSERT_TRUE(read_up_to(f.get(), 4, out));
  EXPECT_EQ(out, "0123");
}

TEST_F(BoundedRead, AFifoIsRefusedWithoutWaitingForAWriter) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  EXPECT_EQ(error_of(path("pipe")),
            path("pipe") + ": is not a regular file (a FIFO): give a world file");
}

TEST_F(BoundedRead, EachReasonAPathCannotBeReadIsNamed) {
  EXPECT_EQ(error_of(path("missing")), path("missing") + ": no such file");
  EXPECT_EQ(error_of("/dev/zero"),
            "/dev/zero: is not a regular file (a character device): give a world file");
  fs::create_directories(path("dir"));
  EXPECT_EQ(error_of(path("dir")), path("dir") + ": is a directory, not a world file");
  fs::create_symlink(path("b"), path("a"));
  fs::create_symlink(path("a"), path("b"));
  EXPECT_EQ(error_of(path("a")), path("a") + ": a loop of symbolic links, not a file");
  std::ofstream(path("f")) << "x";
  EXPECT_EQ(error_of(path("f") + "/below"),
            path("f") + "/below: no such file (a part of its path is not a directory)");
}

}  // namespace
}  // namespace sar
