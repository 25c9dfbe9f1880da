#pragma once
// Saving the user's files so that a failed save never loses what was saved before: the new
// content goes to a temporary file in the target's directory, is flushed and fsync'ed, its
// close is checked, and only then is it renamed over the target (and the directory fsync'ed).
// On any failure the temporary file is removed, the old file is untouched, and FileSaveError
// says which file, which step and the system's reason (errno text, e.g. "File too large").
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelchair_nav {

/// A save that did not complete: what() is "cannot save '<path>': <reason>", the reason naming
/// the step and the system's reason.
class FileSaveError : public std::runtime_error {
 public:
  FileSaveError(const std::string& path, const std::string& reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

/// One file of a save: where, and its whole content.
struct FileContent {
  std::string path;
  std::string content;
};

/// Replaces the file at `path` by `content` (creates it when absent; keeps an existing file's
/// permission bits; writes through a symbolic link to the file it names), or throws
/// FileSaveError leaving the old file as it was.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Several files as one save (e.g. a map's .bt, .yaml and .pgm): every file is written and
/// synced to its temporary file before the first one replaces its target, so that a full disk
/// or a bad path changes none of them. Only a failing rename (rare: same directory) can leave
/// some replaced; the error then says which.
void writeFilesAtomically(const std::vector<FileContent>& files);

/// Why `path` cannot name a file to save ("" when it can): empty, a NUL or control character,
/// leading or trailing white space, a name ending in '/', '.' or "..", an existing directory,
/// a parent directory that does not exist or is not a directory (with the system's reason).
std::string savePathProblem(const std::string& path);

/// `path` fit for a message: control characters (a NUL would end what()) as \xNN.
std::string printablePath(const std::string& path);

}  // namespace wheelchair_nav
