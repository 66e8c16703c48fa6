#pragma once
// CRC-32C (Castagnoli, the iSCSI/ext4/Btrfs polynomial 0x1EDC6F41, reflected
// 0x82F63B78): detects every error burst up to 32 bits and every odd number of
// flipped bits. Uses the SSE 4.2 crc32 instruction where the CPU has it and a
// slice-by-8 table otherwise; both give the same value.
//
//   std::uint32_t c = Crc32c(buf.data(), buf.size());
//   c = Crc32c(more.data(), more.size(), c);  // continues over more bytes
//
// Check value: Crc32c("123456789", 9) == 0xE3069283.

#include <cstddef>
#include <cstdint>

namespace kg {

// CRC-32C of `size` bytes at `data`, continuing from `crc` (0 to start).
std::uint32_t Crc32c(const void* data, std::size_t size, std::uint32_t crc = 0);

// The same with the table only (the reference the instruction path is tested against).
std::uint32_t Crc32cPortable(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace kg
