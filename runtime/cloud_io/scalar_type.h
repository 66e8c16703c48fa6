#pragma once
// The binary scalar types of point cloud files (PCD SIZE / TYPE pairs, PLY
// property types), loaded from and stored to raw bytes in a given byte
// order. Internal to runtime/cloud_io.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace kg {

enum class ScalarType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
};

inline constexpr bool kHostIsLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

// Bytes a value takes.
int SizeOf(ScalarType type);
bool IsFloatingPoint(ScalarType type);

// The T stored at `p`, little-endian when `little_endian`, else big-endian.
template <typename T>
T LoadRaw(const char* p, bool little_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (little_endian != kHostIsLittleEndian) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// Appends `value` to `out`, little-endian when `little_endian`.
template <typename T>
void StoreRaw(T value, bool little_endian, std::string* out) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (little_endian != kHostIsLittleEndian) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

// The value of type `type` at `p`, converted (exact for every type but
// 64-bit integers beyond 2^53).
double LoadAsDouble(const char* p, ScalarType type, bool little_endian);

// The same rounded to a float (a float32 is returned bit for bit, NaN
// payloads included).
inline float LoadFloat(const char* p, ScalarType type, bool little_endian) {
  if (type == ScalarType::kFloat32) return LoadRaw<float>(p, little_endian);
  return static_cast<float>(LoadAsDouble(p, type, little_endian));
}

}  // namespace kg
