#pragma once
// The seal of a model bundle: a checksum over the whole file, kept in the
// HDF5 user block (the first kBundleSealBytes bytes, which HDF5 skips), so a
// bundle is checked before the HDF5 library parses any of it. A flipped bit,
// a truncated copy or bytes appended to the file are refused with a clear
// message instead of reaching HDF5's parser.
//
// Layout of the user block (little-endian):
//   bytes 0-15   magic "kgrasp-bundle\n\0\0"
//   bytes 16-19  seal version (1)
//   bytes 20-23  CRC-32C of the whole file, computed with these 4 bytes zero
//   bytes 24-31  file size in bytes
//   bytes 32-511 zero
//
// BundleWriter builds the bundle in memory with the block reserved, seals the
// image and writes it atomically; BundleReader verifies the seal before
// opening the file.

#include <cstdint>
#include <filesystem>
#include <string>

namespace kg {

inline constexpr std::int64_t kBundleSealBytes = 512;  // the HDF5 user block size

// Writes the seal into the reserved user block of an HDF5 file's image.
// Throws kg::ArgumentError when the image is shorter than the user block.
void SealBundleImage(std::string& image);

// The same for the closed HDF5 file at `path` (rewritten atomically). Throws
// kg::InputError naming the file when it cannot be read or written, or is
// shorter than the user block.
void SealBundleFile(const std::filesystem::path& path);

// Throws kg::InputError naming the file and what is wrong when it is missing,
// unreadable, not sealed (not a bundle, or written by a kgrasp before bundles
// were sealed), of another size than the seal records (truncated or
// extended), or when its checksum does not match (corrupt).
void VerifyBundleSeal(const std::filesystem::path& path);

}  // namespace kg
