#include "runtime/jit/compiled_library.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace hisnet::runtime::jit {
namespace {

namespace fs = std::filesystem;

// Shaped like emitted evaluators: extern "C", noexcept, plain double arrays, metadata entry
// points behind a prefix.
const char* const kTinySource = R"(#include <cmath>
extern "C" {
int tiny_abi_version() noexcept { return 1; }
const char* tiny_spec_hash() noexcept { return "fnv1a64:0123456789abcdef"; }
const char* tiny_metadata() noexcept { return "{\"abi_version\":1}"; }
void tiny_eval(const double* in, double* out) noexcept {
  out[0] = in[0] * in[1] + std::sqrt(in[2]);
}
}
)";

class JitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    cache_ = fs::path(::testing::TempDir()) /
             ("hisnet-jit-test-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(cache_);
  }
  void TearDown() override { fs::remove_all(cache_); }

  JitOptions options(const std::string& prefix = "tiny_") const {
    JitOptions o;
    o.cache_dir = cache_.string();
    o.symbol_prefix = prefix;
    return o;
  }

  fs::path cache_;
};

// Sets an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    had_ = std::getenv(name) != nullptr;
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (had_) {
      ::setenv(name_.c_str(), old_.c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::string old_;
  bool had_ = false;
};

TEST_F(JitTest, CompilesAndCallsATinyFunction) {
  const auto lib = compile_and_load(kTinySource, options());
  ASSERT_TRUE(lib) << lib.message();
  const auto fn = lib.value().function("tiny_eval");
  ASSERT_TRUE(fn) << fn.message();
  const double in[3] = {2.0, 3.0, 16.0};
  double out[1] = {0.0};
  fn.value()(in, out);
  EXPECT_EQ(out[0], 10.0);
  EXPECT_FALSE(lib.value().info().cache_hit);
  EXPECT_GT(lib.value().info().compile_seconds, 0.0);
  EXPECT_EQ(lib.value().metadata(), "{\"abi_version\":1}");
  EXPECT_TRUE(fs::exists(lib.value().info().source_path));
  std::cout << "[ timing  ] compile " << lib.value().info().compile_seconds << " s, total "
            << lib.value().info().total_seconds << " s\n";
}

// Two different libraries loaded one after the other (the first one released) are each
// themselves: the loader must not answer the second with the first (a name it has seen).
TEST_F(JitTest, LibrariesLoadedOneAfterAnotherAreEachTheirOwn) {
  std::string other = kTinySource;
  for (const char* from : {"tiny_abi_version", "tiny_spec_hash", "tiny_metadata", "tiny_eval"}) {
    const std::string f(from);
    other.replace(other.find(f), f.size(), "toy_" + f.substr(5));
  }
  {
    const auto a = compile_and_load(kTinySource, options());
    ASSERT_TRUE(a) << a.message();
  }
  for (int round = 0; round < 2; ++round) {
    const auto b = compile_and_load(other, options("toy_"));
    ASSERT_TRUE(b) << b.message();
    const auto fn = b.value().function("toy_eval");
    ASSERT_TRUE(fn) << fn.message();
    const auto a = compile_and_load(kTinySource, options());
    ASSERT_TRUE(a) << a.message();
    ASSERT_TRUE(a.value().function("tiny_eval")) << round;
  }
}

TEST_F(JitTest, CacheHitIsReusedWithoutRecompiling) {
  const auto first = compile_and_load(kTinySource, options());
  ASSERT_TRUE(first) << first.message();
  const std::string library = first.value().info().library_path;
  const auto mtime = fs::last_write_time(library);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  const auto second = compile_and_load(kTinySource, options());
  ASSERT_TRUE(second) << second.message();
  EXPECT_TRUE(second.value().info().cache_hit);
  EXPECT_EQ(second.value().info().compile_seconds, 0.0);
  EXPECT_EQ(second.value().info().library_path, library);
  EXPECT_EQ(fs::last_write_time(library), mtime);
  std::cout << "[ timing  ] cache miss " << first.value().info().total_seconds << " s, cache hit "
            << second.value().info().total_seconds << " s\n";
}

TEST_F(JitTest, CompilerVersionIsRememberedInTheCache) {
  ASSERT_TRUE(compile_and_load(kTinySource, options()));
  int remembered = 0;
  for (const auto& e : fs::directory_iterator(cache_)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("compiler-", 0) == 0 && e.path().extension() == ".version") {
      ++remembered;
      EXPECT_GT(fs::file_size(e.path()), 0u);
    }
  }
  EXPECT_EQ(remembered, 1);
}

TEST_F(JitTest, KeyDependsOnSourceAndFlags) {
  const auto a = compile_and_load(kTinySource, options());
  JitOptions o1 = options();
  o1.flags.push_back("-O1");
  const auto b = compile_and_load(kTinySource, o1);
  const auto c = compile_and_load(std::string(kTinySource) + "// changed\n", options());
  ASSERT_TRUE(a && b && c);
  EXPECT_NE(a.value().info().key, b.value().info().key);
  EXPECT_NE(a.value().info().key, c.value().info().key);
  EXPECT_FALSE(b.value().info().cache_hit);
}

TEST_F(JitTest, MissingCompilerGivesAClearError) {
  ScopedEnv cxx("CXX", "/nonexistent");
  const auto lib = compile_and_load(kTinySource, options());
  ASSERT_FALSE(lib);
  EXPECT_EQ(lib.status(), Status::CompilerNotFound);
  EXPECT_NE(lib.message().find("'/nonexistent'"), std::string::npos) << lib.message();
  EXPECT_NE(lib.message().find("$CXX"), std::string::npos) << lib.message();
  EXPECT_THROW((void)lib.value(), std::logic_error);
}

TEST_F(JitTest, CompilerFromOptionsOverridesCxxAndMayCarryArguments) {
  ScopedEnv cxx("CXX", "/nonexistent");
  JitOptions o = options();
  o.compiler = "env c++";  // a wrapper followed by the compiler, split without a shell
  const auto lib = compile_and_load(kTinySource, o);
  EXPECT_TRUE(lib) << lib.message();
}

TEST_F(JitTest, SyntaxErrorGivesTheCompilerMessage) {
  const auto lib =
      compile_and_load("extern \"C\" void broken(double* out) { out[0] = ; }\n", options(""));
  ASSERT_FALSE(lib);
  EXPECT_EQ(lib.status(), Status::CompileFailed);
  EXPECT_NE(lib.message().find("error"), std::string::npos) << lib.message();
  EXPECT_NE(lib.message().find("expected primary-expression"), std::string::npos) << lib.message();
  // Nothing half-built is left where the cache would find it.
  for (const auto& e : fs::directory_iterator(cache_)) {
    EXPECT_NE(e.path().extension(), ".so") << e.path();
  }
}

TEST_F(JitTest, CompilerTimeoutIsReported) {
  const fs::path fake = cache_ / "slow-compiler";
  fs::create_directories(cache_);
  {
    std::ofstream script(fake);
    script << "#!/bin/sh\nif [ \"$1\" = --version ]; then echo slow 1.0; exit 0; fi\nsleep 30\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  JitOptions o = options();
  o.compiler = fake.string();
  o.timeout_seconds = 0.3;
  const auto lib = compile_and_load(kTinySource, o);
  EXPECT_EQ(lib.status(), Status::CompileTimedOut) << lib.message();
}

TEST_F(JitTest, MissingSymbolIsReported) {
  const auto lib = compile_and_load(kTinySource, options());
  ASSERT_TRUE(lib) << lib.message();
  const auto fn = lib.value().function("tiny_nope");
  EXPECT_EQ(fn.status(), Status::SymbolNotFound);
  EXPECT_NE(fn.message().find("tiny_nope"), std::string::npos);
}

TEST_F(JitTest, AbiMismatchIsDetected) {
  const auto wrong = compile_and_load(
      "extern \"C\" int old_abi_version() noexcept { return 99; }\n", options("old_"));
  EXPECT_EQ(wrong.status(), Status::AbiMismatch);
  EXPECT_NE(wrong.message().find("99"), std::string::npos) << wrong.message();

  const auto missing =
      compile_and_load("extern \"C\" int unrelated() { return 1; }\n", options("none_"));
  EXPECT_EQ(missing.status(), Status::AbiMismatch);
}

TEST_F(JitTest, SpecHashIsChecked) {
  JitOptions o = options();
  o.expected_spec_hash = "fnv1a64:0123456789abcdef";
  EXPECT_TRUE(compile_and_load(kTinySource, o));
  o.expected_spec_hash = "fnv1a64:ffffffffffffffff";
  const auto stale = compile_and_load(kTinySource, o);
  EXPECT_EQ(stale.status(), Status::SpecHashMismatch);
  EXPECT_NE(stale.message().find("fnv1a64:0123456789abcdef"), std::string::npos);
}

TEST_F(JitTest, CorruptCachedLibraryIsRebuilt) {
  const auto first = compile_and_load(kTinySource, options());
  ASSERT_TRUE(first) << first.message();
  const std::string library = first.value().info().library_path;
  const std::string key = first.value().info().key;
  {
    // A different cache directory, so this process has not dlopen'ed the corrupted path.
    const fs::path other = cache_ / "other";
    fs::create_directories(other);
    std::ofstream(other / fs::path(library).filename()) << "not an ELF file";
    JitOptions o = options();
    o.cache_dir = other.string();
    const auto rebuilt = compile_and_load(kTinySource, o);
    ASSERT_TRUE(rebuilt) << rebuilt.message();
    EXPECT_FALSE(rebuilt.value().info().cache_hit);
    EXPECT_EQ(rebuilt.value().info().key, key);
  }
}

TEST_F(JitTest, ConcurrentCompilesOfTheSameSourceAllSucceed) {
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      const auto lib = compile_and_load(kTinySource, options());
      if (!lib) return;
      const double in[3] = {1.0, 1.0, 4.0};
      double out[1] = {0.0};
      lib.value().function("tiny_eval").value()(in, out);
      ok[i] = out[0] == 3.0;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(ok, (std::vector<int>{1, 1, 1, 1}));
  // No temporaries left behind.
  for (const auto& e : fs::directory_iterator(cache_)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST_F(JitTest, UnwritableCacheDirectoryGivesAnIoError) {
  JitOptions o = options();
  o.cache_dir = "/proc/hisnet-cannot-exist/jit";
  const auto lib = compile_and_load(kTinySource, o);
  EXPECT_EQ(lib.status(), Status::IoError) << lib.message();
}

TEST(DefaultCacheDir, FollowsTheEnvironment) {
  {
    ScopedEnv cache("HISNET_JIT_CACHE", "/x/explicit");
    EXPECT_EQ(default_cache_dir(), "/x/explicit");
  }
  ScopedEnv cache("HISNET_JIT_CACHE", nullptr);
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/x/xdg");
    EXPECT_EQ(default_cache_dir(), "/x/xdg/hisnet/jit");
  }
  ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
  ScopedEnv home("HOME", "/x/home");
  EXPECT_EQ(default_cache_dir(), "/x/home/.cache/hisnet/jit");
}

TEST(StatusName, IsStableForEveryStatus) {
  EXPECT_EQ(status_name(Status::Ok), "ok");
  EXPECT_EQ(status_name(Status::CompileFailed), "compile_failed");
  EXPECT_EQ(status_name(Status::AbiMismatch), "abi_mismatch");
}

}  // namespace
}  // namespace hisnet::runtime::jit
