// The JIT cache across processes (issue 14): two processes that ask for the same uncached
// source at once compile it once; the second waits for the per-key lock, then loads the first
// one's verified library.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "runtime/jit/cache_lock.h"
#include "runtime/jit/compiled_library.h"

namespace hisnet::runtime::jit {
namespace {

namespace fs = std::filesystem;

const char* const kSource = R"(extern "C" {
int lock_abi_version() noexcept { return 1; }
void lock_eval(const double* in, double* out) noexcept { out[0] = 4321.0 * in[0]; }
}
)";

class CacheLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("hisnet-jit-lock-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::replace);
    // A compiler that counts its compiles (not its --version runs) and is slow enough that
    // the two processes overlap.
    compiler_ = dir_ / "counting-c++";
    std::ofstream(compiler_) << "#!/bin/sh\n"
                             << "case \" $* \" in *\" --version \"*) exec c++ \"$@\";; esac\n"
                             << "echo compile >> '" << (dir_ / "compiles").string() << "'\n"
                             << "sleep 1\nexec c++ \"$@\"\n";
    fs::permissions(compiler_, fs::perms::owner_all, fs::perm_options::replace);
  }
  void TearDown() override { fs::remove_all(dir_); }

  JitOptions options() const {
    JitOptions o;
    o.compiler = compiler_.string();
    o.cache_dir = (dir_ / "cache").string();
    o.symbol_prefix = "lock_";
    return o;
  }
  int compiles() const {
    std::ifstream in(dir_ / "compiles");
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  }

  fs::path dir_, compiler_;
};

// In a child: waits for `go`, loads the library, evaluates it; writes "<hit> <waited> <value>".
void child(const JitOptions& options, int go, int report) {
  char byte = 0;
  if (::read(go, &byte, 1) != 1) ::_exit(2);
  const auto lib = compile_and_load(kSource, options);
  std::ostringstream out;
  if (!lib) {
    out << "error " << lib.message();
  } else {
    const double in[1] = {2.0};
    double value[1] = {0.0};
    lib.value().function("lock_eval").value()(in, value);
    out << lib.value().info().cache_hit << " " << lib.value().info().waited_for_lock << " "
        << value[0];
  }
  const std::string text = out.str();
  if (::write(report, text.data(), text.size()) < 0) ::_exit(3);
  ::_exit(0);
}

TEST_F(CacheLockTest, TwoProcessesAskingForTheSameSourceAtOnceCompileItOnce) {
  // The compiler's --version is remembered first, so that both children go straight to the key.
  ASSERT_TRUE(
      compile_and_load("extern \"C\" int lock_abi_version() noexcept { return 1; }", options()));
  const int before = compiles();
  int go[2], reports[2][2];
  ASSERT_EQ(::pipe(go), 0);
  pid_t pids[2];
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(::pipe(reports[i]), 0);
    pids[i] = ::fork();
    ASSERT_GE(pids[i], 0);
    if (pids[i] == 0) child(options(), go[0], reports[i][1]);
    ::close(reports[i][1]);
  }
  ASSERT_EQ(::write(go[1], "xx", 2), 2);  // both start at once
  int hits = 0, waited = 0;
  for (int i = 0; i < 2; ++i) {
    int status = 0;
    ASSERT_EQ(::waitpid(pids[i], &status, 0), pids[i]);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    char buf[512];
    const ssize_t n = ::read(reports[i][0], buf, sizeof buf - 1);
    ASSERT_GT(n, 0);
    std::istringstream in(std::string(buf, static_cast<std::size_t>(n)));
    int hit = 0, wait = 0;
    double value = 0.0;
    ASSERT_TRUE(in >> hit >> wait >> value) << std::string(buf, static_cast<std::size_t>(n));
    EXPECT_EQ(value, 8642.0);  // both loaded a working library
    hits += hit;
    waited += wait;
  }
  EXPECT_EQ(compiles() - before, 1);  // exactly one compiler run
  EXPECT_EQ(hits, 1);                 // the other process loaded the first one's library
  EXPECT_EQ(waited, 1);               // ... after waiting for the lock
}

TEST_F(CacheLockTest, AnotherProcessWaitsUntilTheHolderReleasesTheLock) {
  const std::string path = (dir_ / "k.lock").string();
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  // Forked before the lock is taken, so that the child does not inherit the holder's descriptor.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    char byte = 0;
    if (::read(go[0], &byte, 1) != 1) ::_exit(2);
    std::string e;
    const CacheKeyLock second(path, e);
    ::_exit(second.locked() && second.waited() ? 0 : 1);  // 0: it got the lock after waiting
  }
  std::string error;
  auto first = std::make_unique<CacheKeyLock>(path, error);
  ASSERT_TRUE(first->locked()) << error;
  EXPECT_FALSE(first->waited());
  ASSERT_EQ(::write(go[1], "x", 1), 1);
  ::sleep(1);
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, WNOHANG), 0);  // still waiting while the lock is held
  first.reset();                                   // released
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace
}  // namespace hisnet::runtime::jit
