// Files written whole: a writer killed with SIGKILL while it writes a large file
// leaves the previous file, never a part of the new one; an unkilled one leaves the
// new file; errors name the file.
#include "topocover/core/text_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

namespace topocover {
namespace {

namespace fs = std::filesystem;

TEST(TextFile, WhatIsWrittenIsReadBackAndReplacesTheOldFile) {
  const fs::path p = fs::temp_directory_path() / "topocover_text_file.txt";
  ASSERT_TRUE(WriteTextFile(p.string(), "old\n").ok());
  ASSERT_TRUE(WriteTextFile(p.string(), std::string("new\0bytes\n", 10)).ok());
  Result<std::string> back = ReadTextFile(p.string(), "the test file");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, std::string("new\0bytes\n", 10));
  // Nothing left beside it.
  int others = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(".topocover_text_file.txt.tmp-", 0) == 0)
      ++others;
  EXPECT_EQ(others, 0);
  const Status bad = WriteTextFile("/nonexistent/dir/f.txt", "x");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().source, "/nonexistent/dir/f.txt");
}

TEST(TextFile, AWriterKilledWhileWritingLeavesThePreviousFileWhole) {
  // 64 MB take a tenth of a second or more to write: kills at seeded moments within
  // the first half of that time land while the bytes go out. After each, the file is the
  // old one or the whole new one.
  const fs::path p = fs::temp_directory_path() / "topocover_text_file_kill.txt";
  const std::string old_text = "the previous file\n";
  const std::string new_text = std::string(64 << 20, 'x') + "end\n";
  ASSERT_TRUE(WriteTextFile(p.string(), old_text).ok());
  // How long one write takes here.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(WriteTextFile((p.string() + ".timing"), new_text).ok());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fs::remove(p.string() + ".timing");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> when(0.0, 0.5 * seconds);
  int killed = 0, old_seen = 0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(WriteTextFile(p.string(), old_text).ok());
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) _exit(WriteTextFile(p.string(), new_text).ok() ? 0 : 1);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const bool was_killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    killed += was_killed ? 1 : 0;
    Result<std::string> now = ReadTextFile(p.string(), "the test file");
    ASSERT_TRUE(now.ok());
    const bool is_old = *now == old_text, is_new = *now == new_text;
    EXPECT_TRUE(is_old || is_new)
        << "try " << k << ": a torn file of " << now->size() << " bytes";
    if (!was_killed) EXPECT_TRUE(is_new) << "try " << k;
    old_seen += is_old ? 1 : 0;
    for (const auto& e : fs::directory_iterator(p.parent_path())) {
      if (e.path().filename().string().rfind(".topocover_text_file_kill.txt.tmp-", 0) ==
          0)
        fs::remove(e.path());
    }
  }
  std::printf("a write takes %.3f s; %d of 20 writers killed, %d left the old file\n",
              seconds, killed, old_seen);
  // The kills did land while writing (else this test would show nothing).
  EXPECT_GE(old_seen, 5);
}

}  // namespace
}  // namespace topocover
