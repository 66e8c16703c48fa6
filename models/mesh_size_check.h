#pragma once
// Checks of the sizes a mesh file declares against the file's own size, run
// before the parser allocates anything: a PLY header that declares 10^9
// faces in a 1 kB file, or a binary STL whose triangle count runs past its
// end, is refused with a message instead of an attempt to allocate for it.

#include <filesystem>

namespace kg {

// Throws kg::InputError naming `path` when the binary STL is shorter than
// its 84-byte header or than the triangles its header counts. ASCII STL
// ("solid ...") is not checked.
void CheckBinaryStlSize(const std::filesystem::path& path);

// Throws kg::InputError naming `path` when the elements its PLY header
// declares need more bytes than follow the header (at least 2 bytes per ASCII
// property, the type's size per binary one), or when the header has no
// end_header within 64 KiB. A header this check cannot read is left to the
// parser.
void CheckPlyDeclaredSize(const std::filesystem::path& path);

}  // namespace kg
