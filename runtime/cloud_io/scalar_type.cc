#include "runtime/cloud_io/scalar_type.h"

namespace kg {

int SizeOf(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8:
    case ScalarType::kUint8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUint16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUint32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kInt64:
    case ScalarType::kUint64:
    case ScalarType::kFloat64:
      return 8;
  }
  return 0;
}

bool IsFloatingPoint(ScalarType type) {
  return type == ScalarType::kFloat32 || type == ScalarType::kFloat64;
}

double LoadAsDouble(const char* p, ScalarType type, bool little_endian) {
  switch (type) {
    case ScalarType::kInt8:
      return LoadRaw<int8_t>(p, little_endian);
    case ScalarType::kUint8:
      return LoadRaw<uint8_t>(p, little_endian);
    case ScalarType::kInt16:
      return LoadRaw<int16_t>(p, little_endian);
    case ScalarType::kUint16:
      return LoadRaw<uint16_t>(p, little_endian);
    case ScalarType::kInt32:
      return LoadRaw<int32_t>(p, little_endian);
    case ScalarType::kUint32:
      return LoadRaw<uint32_t>(p, little_endian);
    case ScalarType::kInt64:
      return static_cast<double>(LoadRaw<int64_t>(p, little_endian));
    case ScalarType::kUint64:
      return static_cast<double>(LoadRaw<uint64_t>(p, little_endian));
    case ScalarType::kFloat32:
      return LoadRaw<float>(p, little_endian);
    case ScalarType::kFloat64:
      return LoadRaw<double>(p, little_endian);
  }
  return 0;
}

}  // namespace kg
