#pragma once
// Output files are written to a temporary beside the target and renamed into
// place, so a failure (a throw, a full disk, an unwritable folder) never
// leaves a half-written file under the target's name.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace kg {

// Calls write(tmp) to create the temporary `tmp` (same folder, same
// extension as `path`, for writers that pick the format by it), then renames
// it onto `path`. When write throws, its exception is rethrown; when tmp was
// not created or cannot be renamed, throws kg::InputError naming `path`. The
// temporary is removed on every failure.
void WriteAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& write);

// The same for a writer of a binary std::ostream; a stream that failed is a
// kg::InputError naming `path`.
void WriteStreamAtomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream& out)>& write);

// Removes the temporaries "<path>.tmp.<pid>..." that a writer killed before
// it could clean up (SIGKILL, power loss) left beside `path`: those whose
// process is gone. Every writer here calls it before it starts.
void RemoveStaleTemporaries(const std::filesystem::path& path);

// Throws kg::InputError naming `path` when the folder it would be written in
// does not exist. Commands call it for their outputs before long work, so that
// a mistyped output path fails at once rather than after the work.
void CheckOutputFolder(const std::filesystem::path& path);

// Writes `text` to `path`.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace kg
