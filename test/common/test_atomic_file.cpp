// writeFileAtomically / writeFilesAtomically: a save either replaces the file completely or
// throws FileSaveError saying why, leaving the old file byte for byte and no temporary file.
// "Full disk" is RLIMIT_FSIZE (writes past it fail with EFBIG); "unwritable" paths are a parent
// that is a regular file (ENOTDIR) or missing (ENOENT): the tests run as root.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "scratch_files.hpp"
#include "wheelchair_nav/common/atomic_file.hpp"

namespace wheelchair_nav {
namespace {

using namespace testing_files;

class AtomicFile : public ScratchDirTest {};

TEST_F(AtomicFile, CreatesAndReplacesFiles) {
  const std::string file = path("data.csv");
  writeFileAtomically(file, "a,b\n1,2\n");
  EXPECT_EQ(readBytes(file), "a,b\n1,2\n");
  ::chmod(file.c_str(), 0640);
  writeFileAtomically(file, std::string("binary\0bytes", 12));
  EXPECT_EQ(readBytes(file), std::string("binary\0bytes", 12));
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u) << "the replaced file's permissions were not kept";
  if (::geteuid() == 0 && ::chown(file.c_str(), 1234, 5678) == 0) {  // a user's file saved by a root node
    writeFileAtomically(file, "again");
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_uid, 1234u);
    EXPECT_EQ(st.st_gid, 5678u);
  }
  writeFileAtomically(file, "");
  EXPECT_EQ(readBytes(file), "");
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"data.csv"}));
}

TEST_F(AtomicFile, FullDiskKeepsTheOldFile) {
  const std::string file = path("trajectory.tum");
  writeFileAtomically(file, "old content\n");
  const std::string big(1 << 20, 'x');
  std::string error;
  {
    FileSizeLimit full(64 * 1024);
    ASSERT_TRUE(full.ok());
    error = errorOf<FileSaveError>([&] { writeFileAtomically(file, big); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_NE(error.find(file), std::string::npos) << error;
  EXPECT_TRUE(holdsBytes(file, "old content\n"));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"trajectory.tum"}));
}

// A small file fits in any buffer: the error may only show at the flush or close.
TEST_F(AtomicFile, FullDiskOnASmallFileIsReported) {
  const std::string file = path("small.json");
  writeFileAtomically(file, "{}\n");
  std::string error;
  {
    FileSizeLimit full(8);
    ASSERT_TRUE(full.ok());
    error = errorOf<FileSaveError>([&] { writeFileAtomically(file, "{\"a\": 1, \"b\": 2}\n"); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_TRUE(holdsBytes(file, "{}\n"));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"small.json"}));
}

TEST_F(AtomicFile, UnwritablePathsAreRefusedWithTheReason) {
  writeBytes(path("plain_file"), "keep");
  const std::string not_dir = errorOf<FileSaveError>([&] { writeFileAtomically(path("plain_file/x.csv"), "data"); });
  EXPECT_NE(not_dir.find("Not a directory"), std::string::npos) << "'" << not_dir << "'";
  EXPECT_NE(not_dir.find(path("plain_file/x.csv")), std::string::npos) << not_dir;
  const std::string missing = errorOf<FileSaveError>([&] { writeFileAtomically(path("missing/x.csv"), "data"); });
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << "'" << missing << "'";
  fs::create_directory(path("a_directory"));
  const std::string is_dir = errorOf<FileSaveError>([&] { writeFileAtomically(path("a_directory"), "data"); });
  EXPECT_NE(is_dir.find("is a directory"), std::string::npos) << "'" << is_dir << "'";
  EXPECT_NE(errorOf<FileSaveError>([&] { writeFileAtomically("", "data"); }), "");
  // A NUL inside the name would silently cut it short at the system call.
  const std::string nul = errorOf<FileSaveError>([&] { writeFileAtomically(path("a") + std::string(1, '\0') + "b", "data"); });
  EXPECT_NE(nul.find("NUL"), std::string::npos) << "'" << nul << "'";
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"a_directory", "plain_file"}));
  EXPECT_TRUE(fs::is_empty(path("a_directory")));
  EXPECT_TRUE(holdsBytes(path("plain_file"), "keep"));
}

TEST_F(AtomicFile, WritesThroughASymbolicLink) {
  writeFileAtomically(path("real.yaml"), "old\n");
  fs::create_symlink("real.yaml", path("link.yaml"));
  writeFileAtomically(path("link.yaml"), "new\n");
  EXPECT_TRUE(fs::is_symlink(path("link.yaml")));
  EXPECT_EQ(readBytes(path("real.yaml")), "new\n");
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"link.yaml", "real.yaml"}));
}

TEST_F(AtomicFile, SeveralFilesChangeTogetherOrNotAtAll) {
  writeFilesAtomically({{path("map.bt"), "bt0"}, {path("map.yaml"), "yaml0"}, {path("map.pgm"), "pgm0"}});
  EXPECT_EQ(readBytes(path("map.yaml")), "yaml0");
  // The last file does not fit: none is replaced.
  std::string error;
  {
    FileSizeLimit full(1024);
    ASSERT_TRUE(full.ok());
    error = errorOf<FileSaveError>([&] {
      writeFilesAtomically({{path("map.bt"), "bt1"}, {path("map.yaml"), "yaml1"}, {path("map.pgm"), std::string(4096, 'p')}});
    });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_NE(error.find(path("map.pgm")), std::string::npos) << error;
  EXPECT_TRUE(holdsBytes(path("map.bt"), "bt0"));
  EXPECT_TRUE(holdsBytes(path("map.yaml"), "yaml0"));
  EXPECT_TRUE(holdsBytes(path("map.pgm"), "pgm0"));
  // One bad path: none is written.
  const std::string bad = errorOf<FileSaveError>([&] { writeFilesAtomically({{path("map.bt"), "bt2"}, {path("no/map.yaml"), "y"}}); });
  EXPECT_NE(bad.find("No such file or directory"), std::string::npos) << "'" << bad << "'";
  EXPECT_TRUE(holdsBytes(path("map.bt"), "bt0"));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"map.bt", "map.pgm", "map.yaml"}));
}

TEST_F(AtomicFile, SavePathProblems) {
  writeBytes(path("plain_file"), "x");
  EXPECT_EQ(savePathProblem(path("map")), "");
  EXPECT_EQ(savePathProblem(path("plain_file")), "");  // an existing file may be replaced
  EXPECT_NE(savePathProblem(""), "");
  EXPECT_NE(savePathProblem(path("dir/")).find("'/'"), std::string::npos);
  EXPECT_NE(savePathProblem(dir_.string()).find("is a directory"), std::string::npos);
  EXPECT_NE(savePathProblem(path("..")), "");
  EXPECT_NE(savePathProblem(path("missing/map")).find("No such file or directory"), std::string::npos);
  EXPECT_NE(savePathProblem(path("plain_file/map")).find("Not a directory"), std::string::npos);
  EXPECT_NE(savePathProblem(path("a\nb")).find("control character"), std::string::npos);
  EXPECT_NE(savePathProblem(std::string("/tmp/a\0b", 8)).find("NUL"), std::string::npos);
  EXPECT_NE(savePathProblem(path("map ")).find("white space"), std::string::npos);
  EXPECT_EQ(savePathProblem("relative_name"), "");  // the working directory exists
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
