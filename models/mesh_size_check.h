#pragma once
// Checks of a mesh file's header, run before the parser sees it: a PLY
// header that declares 10^9 faces in a 1 kB file, or a binary STL whose
// triangle count runs past its end, is refused with a message instead of an
// attempt to allocate for it, and a PLY header the parser would abort on is
// refused too.

#include <filesystem>

namespace kg {

// Throws kg::InputError naming `path` when the binary STL is shorter than
// its 84-byte header or than the triangles its header counts. ASCII STL
// ("solid ...") is not checked.
void CheckBinaryStlSize(const std::filesystem::path& path);

// Reads the PLY header of `path` and throws kg::InputError naming the file
// and the line when a keyword, format or property type is not PLY's (Assimp
// aborts the process on some of these), when it has no end_header within
// 64 KiB, or when the elements it declares need more bytes than follow the
// header (at least 2 bytes per ASCII property, the type's size per binary
// one). A file that does not start with "ply" is left to the parser.
void CheckPlyHeader(const std::filesystem::path& path);

}  // namespace kg
