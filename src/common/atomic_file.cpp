// Atomic saves (see atomic_file.hpp): temporary file beside the target, write, fsync, checked
// close, rename over the target, fsync of the directory; the temporary file is removed on any
// failure.
#include "wheelchair_nav/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>

namespace wheelchair_nav {

namespace {

std::string systemReason(int error) { return std::strerror(error); }

FileSaveError saveError(const std::string& path, const std::string& why) { return FileSaveError(path, why); }

/// The directory part of `path` ("." when it has none).
std::string parentOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string nameOf(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

/// The file a save of `path` replaces: the file a symbolic link names (renaming over the link
/// would replace the link by a plain file), else `path` itself.
std::string replacedFile(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  char resolved[PATH_MAX];
  if (::realpath(path.c_str(), resolved) == nullptr) return path;  // dangling: replace the link
  return resolved;
}

/// A written, synced and closed temporary file waiting to be renamed over `target`.
struct StagedFile {
  std::string requested;  ///< the path the caller named (for messages)
  std::string target;
  std::string temporary;
};

void removeTemporaries(const std::vector<StagedFile>& staged, size_t from = 0) {
  for (size_t i = from; i < staged.size(); ++i) ::unlink(staged[i].temporary.c_str());
}

/// Creates a temporary file beside `target` that no one else uses (O_EXCL), with the target's
/// permission bits and (where allowed) owner when it exists, else 0666 less the umask, as a new
/// file would get. The name is cut to stay within NAME_MAX.
int createTemporary(const std::string& requested, const std::string& target, std::string* temporary) {
  std::random_device random;
  const std::string stem =
      parentOf(target) + "/." + nameOf(target).substr(0, 160) + ".tmp-" + std::to_string(::getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    *temporary = stem + std::to_string(random());
    const int fd = ::open(temporary->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      struct stat st {};
      const bool replaces = ::stat(target.c_str(), &st) == 0;
      if (replaces && ::fchmod(fd, st.st_mode & 07777) != 0) {
        const int error = errno;
        ::close(fd);
        ::unlink(temporary->c_str());
        throw saveError(requested, "cannot give the temporary file the old file's permissions: " + systemReason(error));
      }
      if (replaces && ::fchown(fd, st.st_uid, st.st_gid) != 0) {
        // Not root: the new file is the caller's, as a rewrite in place would be for a new file.
      }
      return fd;
    }
    if (errno != EEXIST) break;
  }
  throw saveError(requested, "cannot create a temporary file in '" + parentOf(target) + "': " + systemReason(errno));
}

/// Writes `file` to a temporary file beside its target: written, fsync'ed and closed, each
/// checked (a full disk may show only at the fsync or the close).
StagedFile stage(const FileContent& file) {
  if (const std::string problem = savePathProblem(file.path); !problem.empty()) throw saveError(file.path, problem);
  StagedFile staged{file.path, replacedFile(file.path), ""};
  const int fd = createTemporary(file.path, staged.target, &staged.temporary);
  const auto fail = [&](const std::string& step, int error) {
    ::unlink(staged.temporary.c_str());
    return saveError(file.path, step + ": " + systemReason(error));
  };
  size_t written = 0;
  while (written < file.content.size()) {
    const ssize_t n = ::write(fd, file.content.data() + written, file.content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      throw fail("writing " + std::to_string(file.content.size()) + " bytes failed after " + std::to_string(written),
                 error);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    throw fail("flushing to the disk (fsync) failed", error);
  }
  if (::close(fd) != 0) throw fail("closing the file failed", errno);
  return staged;
}

/// Makes the renames durable: a crash after the rename must not bring the old entry back.
/// EINVAL: the file system does not sync directories (nothing to do).
void syncDirectory(const std::string& dir, const std::string& requested) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw saveError(requested, "written, but its directory cannot be opened to sync it: " + systemReason(errno));
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;
  const int error = errno;
  ::close(fd);
  if (!synced) throw saveError(requested, "written, but syncing its directory failed: " + systemReason(error));
}

}  // namespace

FileSaveError::FileSaveError(const std::string& path, const std::string& reason)
    : std::runtime_error("cannot save '" + printablePath(path) + "': " + reason), path_(path), reason_(reason) {}

std::string printablePath(const std::string& path) {
  std::string out;
  for (const char ch : path) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
      continue;
    }
    char code[8];
    std::snprintf(code, sizeof(code), "\\x%02x", u);
    out += code;
  }
  return out;
}

std::string savePathProblem(const std::string& path) {
  if (path.empty()) return "the path is empty";
  if (path.find('\0') != std::string::npos) return "the path contains a NUL character";
  for (const char ch : path) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof(code), "0x%02x", u);
      return std::string("the path contains a control character (") + code + ")";
    }
  }
  if (path.front() == ' ' || path.back() == ' ') return "the path starts or ends with white space";
  if (path.back() == '/') return "the path ends in '/': it names a directory, not a file";
  const std::string name = nameOf(path);
  if (name == "." || name == "..") return "the path ends in '" + name + "': it names a directory, not a file";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return "'" + path + "' is a directory";
  const std::string parent = parentOf(path);
  if (::stat(parent.c_str(), &st) != 0) return "its directory '" + parent + "' cannot be used: " + systemReason(errno);
  if (!S_ISDIR(st.st_mode)) return "its directory '" + parent + "' cannot be used: " + systemReason(ENOTDIR);
  return "";
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFilesAtomically({FileContent{path, content}});
}

void writeFilesAtomically(const std::vector<FileContent>& files) {
  std::vector<StagedFile> staged;
  staged.reserve(files.size());
  try {
    for (const FileContent& file : files) staged.push_back(stage(file));
  } catch (...) {
    removeTemporaries(staged);
    throw;
  }
  std::string replaced;
  for (size_t i = 0; i < staged.size(); ++i) {
    if (::rename(staged[i].temporary.c_str(), staged[i].target.c_str()) != 0) {
      const int error = errno;
      removeTemporaries(staged, i);
      throw saveError(staged[i].requested, "renaming the temporary file over it failed: " + systemReason(error) +
                                               (replaced.empty() ? "" : " (already replaced:" + replaced + ")"));
    }
    replaced += " " + staged[i].requested;
  }
  std::set<std::string> synced;
  for (const StagedFile& file : staged) {
    if (synced.insert(parentOf(file.target)).second) syncDirectory(parentOf(file.target), file.requested);
  }
}

}  // namespace wheelchair_nav
