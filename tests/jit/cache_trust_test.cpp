// The JIT cache verifies before it loads (issue 12): a cached library is dlopen'ed only when
// its SHA-256 is the one recorded at build time, in a private cache folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/jit/compiled_library.h"
#include "runtime/jit/process.h"

namespace hisnet::runtime::jit {
namespace {

namespace fs = std::filesystem;

// One distinctive coefficient, easy to find in the library's bytes.
const char* const kSource = R"(extern "C" {
int trust_abi_version() noexcept { return 1; }
void trust_eval(const double* in, double* out) noexcept { out[0] = 1234.5678 * in[0]; }
}
)";

class CacheTrustTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    cache_ = fs::path(::testing::TempDir()) /
             ("hisnet-jit-trust-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(cache_);
  }
  void TearDown() override { fs::remove_all(cache_); }

  JitOptions options() const {
    JitOptions o;
    o.cache_dir = cache_.string();
    o.symbol_prefix = "trust_";
    return o;
  }
  // Builds the library once (and unloads it); returns its path.
  std::string build() {
    const auto lib = compile_and_load(kSource, options());
    EXPECT_TRUE(lib) << lib.message();
    return lib ? lib.value().info().library_path : std::string();
  }
  // Loads again and returns trust_eval(1).
  double evaluate(LoadInfo* info = nullptr) {
    const auto lib = compile_and_load(kSource, options());
    EXPECT_TRUE(lib) << lib.message();
    if (!lib) return 0.0;
    if (info) *info = lib.value().info();
    const double in[1] = {1.0};
    double out[1] = {0.0};
    lib.value().function("trust_eval").value()(in, out);
    return out[0];
  }

  fs::path cache_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces `path` by a new file (a new inode: nothing of the old mapping is reused).
void replace_with(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".new";
  std::ofstream(tmp, std::ios::binary) << bytes;
  fs::rename(tmp, path);
}

TEST_F(CacheTrustTest, ALibraryWithOneAlteredCoefficientIsRejectedByTheHashAndRebuilt) {
  const std::string library = build();
  std::string bytes = slurp(library);
  const double original = 1234.5678, forged = 12345.678;
  char pattern[sizeof(double)];
  std::memcpy(pattern, &original, sizeof pattern);
  const std::size_t at = bytes.find(std::string(pattern, sizeof pattern));
  ASSERT_NE(at, std::string::npos) << "the coefficient is not in the library";
  std::memcpy(&bytes[at], &forged, sizeof forged);
  replace_with(library, bytes);
  LoadInfo info;
  EXPECT_DOUBLE_EQ(evaluate(&info), original);
  EXPECT_FALSE(info.cache_hit);
  EXPECT_NE(info.rebuild_reason.find("SHA-256 differs"), std::string::npos) << info.rebuild_reason;
}

TEST_F(CacheTrustTest, ATruncatedLibraryIsRebuiltNotCrashedOn) {
  const std::string library = build();
  const std::string bytes = slurp(library);
  replace_with(library, bytes.substr(0, bytes.size() / 2));
  LoadInfo info;
  EXPECT_DOUBLE_EQ(evaluate(&info), 1234.5678);
  EXPECT_FALSE(info.cache_hit);
  // And the rebuilt library is trusted again.
  EXPECT_DOUBLE_EQ(evaluate(&info), 1234.5678);
  EXPECT_TRUE(info.cache_hit);
}

TEST_F(CacheTrustTest, AForeignLibraryWithAConstructorNeverRuns) {
  const std::string library = build();
  const fs::path marker = cache_ / "constructor-ran";
  const fs::path foreign_source = cache_ / "foreign.cpp";
  std::ofstream(foreign_source)
      << "#include <cstdio>\n"
      << "__attribute__((constructor)) static void run() { std::fclose(std::fopen(\""
      << marker.string() << "\", \"w\")); }\n"
      << "extern \"C\" int trust_abi_version() noexcept { return 1; }\n"
      << "extern \"C\" void trust_eval(const double*, double* out) noexcept { out[0] = 0; }\n";
  const fs::path foreign = cache_ / "foreign.so";
  const ProcessResult made = run_process(
      {"c++", "-shared", "-fPIC", "-o", foreign.string(), foreign_source.string()}, 120.0);
  ASSERT_TRUE(made.succeeded()) << made.output;
  fs::rename(foreign, library);
  LoadInfo info;
  EXPECT_DOUBLE_EQ(evaluate(&info), 1234.5678);
  EXPECT_FALSE(fs::exists(marker)) << "the foreign library's constructor ran";
  EXPECT_FALSE(info.cache_hit);
}

TEST_F(CacheTrustTest, ALibraryWithoutARecordedHashIsRebuilt) {
  const std::string library = build();
  ASSERT_TRUE(fs::exists(library + ".sha256"));
  fs::remove(library + ".sha256");
  LoadInfo info;
  EXPECT_DOUBLE_EQ(evaluate(&info), 1234.5678);
  EXPECT_FALSE(info.cache_hit);
  EXPECT_NE(info.rebuild_reason.find("no hash"), std::string::npos) << info.rebuild_reason;
}

TEST_F(CacheTrustTest, TheCacheFolderIsCreatedPrivate) {
  build();
  struct stat st {};
  ASSERT_EQ(::stat(cache_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
}

TEST_F(CacheTrustTest, AWorldWritableCacheFolderIsRefused) {
  fs::create_directories(cache_);
  ::chmod(cache_.c_str(), 0777);
  const auto lib = compile_and_load(kSource, options());
  ASSERT_FALSE(lib);
  EXPECT_EQ(lib.status(), Status::IoError);
  EXPECT_NE(lib.message().find("writable by other users"), std::string::npos) << lib.message();
}

TEST_F(CacheTrustTest, ACacheFolderOfAnotherUserIsRefusedAlsoAsTheTmpFallback) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user";
  // What another user's /tmp/hisnet-jit-<uid> looks like: theirs, world-writable.
  fs::create_directories(cache_);
  ::chmod(cache_.c_str(), 0777);
  ASSERT_EQ(::chown(cache_.c_str(), 65534, 65534), 0);
  const auto lib = compile_and_load(kSource, options());
  ASSERT_FALSE(lib);
  EXPECT_EQ(lib.status(), Status::IoError);
  EXPECT_NE(lib.message().find("owned by user 65534"), std::string::npos) << lib.message();
}

}  // namespace
}  // namespace hisnet::runtime::jit
