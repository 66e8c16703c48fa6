#pragma once
// Tests run once per PPF kernel variant:
//
//   class FooAtLevel : public testing::PpfSimdLevelTest<> {};
//   TEST_P(FooAtLevel, SameAsScalar) { ... GetParam() ... }
//   INSTANTIATE_TEST_SUITE_P(Levels, FooAtLevel, testing::AllPpfSimdLevels(),
//                            testing::PpfSimdLevelName);
//
// A level this CPU (or this build) does not run is skipped with a message.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "runtime/ppf/ppf_simd.h"

namespace kg {

// Test parameters print as their names.
inline void PrintTo(PpfSimdLevel level, std::ostream* os) { *os << ToString(level); }

namespace testing {

// A parameterised fixture over the levels, on top of the fixture `Base`.
template <typename Base = ::testing::Test>
class PpfSimdLevelTest : public Base, public ::testing::WithParamInterface<PpfSimdLevel> {
 protected:
  void SetUp() override {
    Base::SetUp();
    if (!IsPpfSimdLevelSupported(GetParam())) {
      GTEST_SKIP() << "the " << ToString(GetParam())
                   << " kernels: this CPU does not run them (or this build has none)";
    }
  }
};

// Every concrete level (not kAuto), supported or not.
inline auto AllPpfSimdLevels() {
  return ::testing::Values(PpfSimdLevel::kScalar, PpfSimdLevel::kAvx2, PpfSimdLevel::kAvx512);
}

inline std::string PpfSimdLevelName(const ::testing::TestParamInfo<PpfSimdLevel>& info) {
  return std::string(ToString(info.param));
}

}  // namespace testing
}  // namespace kg
