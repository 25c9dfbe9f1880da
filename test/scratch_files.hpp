#pragma once
// Test helpers for saves: a scratch directory per test, whole-file reads, and a "full disk"
// without root tricks (the tests run as root, so permission bits cannot make a path unwritable):
// RLIMIT_FSIZE with SIGXFSZ ignored makes every write past the limit fail with EFBIG.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wheelchair_nav {
namespace testing_files {

namespace fs = std::filesystem;

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  out.close();
  if (!out) ADD_FAILURE() << "test setup: cannot write " << path;
}

/// Whether `path` holds exactly `expected` (a short message instead of a dump of binary bytes).
inline ::testing::AssertionResult holdsBytes(const std::string& path, const std::string& expected) {
  const std::string actual = readBytes(path);
  if (actual == expected) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << path << " changed: " << actual.size() << " bytes, expected "
                                       << expected.size() << " (the file saved before)";
}

/// What `save` threw (an Error's what()), "" when it did not throw; any other exception goes
/// through, failing the test.
template <typename Error = std::runtime_error, typename Save>
std::string errorOf(Save save) {
  try {
    save();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The names in `dir` (to see that no temporary file is left behind).
inline std::set<std::string> namesIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

/// While alive, no file of this process can grow past `bytes` (writes beyond fail with EFBIG):
/// a full disk. Print nothing while it lives (a redirected stdout is a file too).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ok_ = ::getrlimit(RLIMIT_FSIZE, &old_) == 0;
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit limited = old_;
    limited.rlim_cur = bytes;
    ok_ = ok_ && ::setrlimit(RLIMIT_FSIZE, &limited) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  struct rlimit old_ {};
  void (*old_handler_)(int) = SIG_DFL;
  bool ok_ = false;
};

/// A scratch directory for one test, removed after it.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("wheelchair_nav_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace testing_files
}  // namespace wheelchair_nav
