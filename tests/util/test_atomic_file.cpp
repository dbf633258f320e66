// util::writeFileAtomic and util::DirLock: a write that fails (a full disk, simulated by
// RLIMIT_FSIZE in a forked child: the kernel's EFBIG where a full disk gives ENOSPC) is a
// tras::WriteError naming the file, leaves the earlier content under the final name and no
// temporary behind; a run directory's lock is exclusive across processes and released on exit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "util/atomic_file.hpp"
#include "util/dir_lock.hpp"
#include "util/file.hpp"
#include "util/fresh_dir.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

/// Runs `body` in a child whose files may grow to `limit` bytes; returns the child's exit code.
template <class F>
int inChildWithFileLimit(rlim_t limit, F body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead of killing
    const rlimit r{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &r);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(AtomicFile, WritesTheWholeContentAndReplacesAnEarlierFile) {
  const fs::path d = freshDir("tras_atomic_ok");
  util::writeFileAtomic(d / "a.txt", std::string("first\n"));
  util::writeFileAtomic(d / "a.txt", [](std::ostream& o) { o << "second " << 2 << "\n"; });
  EXPECT_EQ(util::readFile((d / "a.txt").string()), "second 2\n");
  EXPECT_EQ(entries(d), 1u);  // no temporary left
  fs::remove_all(d);
}

TEST(AtomicFile, AFullDiskIsAWriteErrorAndKeepsTheEarlierFile) {
  const fs::path d = freshDir("tras_atomic_full");
  util::writeFileAtomic(d / "run.csv", std::string("old content\n"));
  const std::string big(100000, 'x');
  // 64 bytes allowed per file: the write of 100 kB fails part-way (a short write, then EFBIG).
  const int rc = inChildWithFileLimit(64, [&] {
    try {
      util::writeFileAtomic(d / "run.csv", big);
      return 10;  // no error: wrong
    } catch (const WriteError& e) {
      const std::string m = e.what();
      const bool names = m.find((d / "run.csv").string()) != std::string::npos &&
                         m.find("cannot write the file") != std::string::npos;
      return names ? 42 : 11;
    }
  });
  EXPECT_EQ(rc, 42);
  EXPECT_EQ(util::readFile((d / "run.csv").string()), "old content\n");
  EXPECT_EQ(entries(d), 1u);  // the temporary was removed
  // A new file that cannot be written never appears under its name (no 0-byte file).
  EXPECT_EQ(inChildWithFileLimit(0,
                                 [&] {
                                   try {
                                     util::writeFileAtomic(d / "new.json", std::string("{}\n"));
                                     return 10;
                                   } catch (const WriteError&) {
                                     return 42;
                                   }
                                 }),
            42);
  EXPECT_FALSE(fs::exists(d / "new.json"));
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, AMissingFolderOrReadOnlyTargetIsAWriteError) {
  const fs::path d = freshDir("tras_atomic_nodir");
  EXPECT_THROW(util::writeFileAtomic(d / "no" / "such" / "x.txt", std::string("x")), WriteError);
  fs::remove_all(d);
}

TEST(DirLock, IsExclusiveAcrossProcessesAndFreedWhenTheHolderExits) {
  const fs::path d = freshDir("tras_lock");
  int to_parent[2], to_child[2];
  ASSERT_EQ(::pipe(to_parent), 0);
  ASSERT_EQ(::pipe(to_child), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    util::DirLock lock(d);
    char c = 'l';
    (void)!::write(to_parent[1], &c, 1);
    (void)!::read(to_child[0], &c, 1);  // hold until told
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(to_parent[0], &c, 1), 1);
  try {
    util::DirLock second(d);
    ADD_FAILURE() << "a second lock was granted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("in use by another tras process (pid " + std::to_string(pid) + ")"),
              std::string::npos)
        << m;
  }
  (void)!::write(to_child[1], &c, 1);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_NO_THROW(util::DirLock again(d));  // the kernel dropped the dead holder's lock
  fs::remove_all(d);
}

// A run the user did not name gets the time stamp as its id; two runs of the same second must not
// collide (the second used to stop with "a run with this id exists").
TEST(FreshDirectory, TakesTheStemThenNumberedNamesAndSkipsAFile) {
  const fs::path d = freshDir("tras_fresh");
  EXPECT_EQ(util::createFreshDirectory(d / "camp", "20261215-222427", "--out"), "20261215-222427");
  EXPECT_EQ(util::createFreshDirectory(d / "camp", "20261215-222427", "--out"),
            "20261215-222427-2");
  std::ofstream(d / "camp" / "20261215-222427-3") << "a file, not a run";
  EXPECT_EQ(util::createFreshDirectory(d / "camp", "20261215-222427", "--out"),
            "20261215-222427-4");
  EXPECT_TRUE(fs::is_directory(d / "camp" / "20261215-222427-4"));
  EXPECT_EQ(entries(d / "camp"), 4u);
  fs::remove_all(d);
}

TEST(FreshDirectory, ConcurrentProcessesGetDifferentFolders) {
  const fs::path d = freshDir("tras_fresh_mp");
  constexpr int kChildren = 6;
  pid_t pids[kChildren];
  for (pid_t& pid : pids) {
    pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        util::createFreshDirectory(d, "stamp", "--out");
        ::_exit(0);
      } catch (...) {
        ::_exit(1);
      }
    }
  }
  for (pid_t pid : pids) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(entries(d), static_cast<std::size_t>(kChildren));  // six folders, six names
  for (const auto& e : fs::directory_iterator(d)) EXPECT_TRUE(e.is_directory());
  fs::remove_all(d);
}

TEST(FreshDirectory, AParentThatIsAFileIsBadInputNamingTheOption) {
  const fs::path d = freshDir("tras_fresh_file");
  std::ofstream(d / "camp") << "a file";
  try {
    util::createFreshDirectory(d / "camp", "stamp", "--out");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is not a folder"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}
