#include "sim/episode/fault_rates.h"

#include <gtest/gtest.h>

#include <map>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseFaultRates(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultRatesTest, ParsesKindsWithAndWithoutRates) {
  const FaultRates r = ParseFaultRates("dropped_frame:0.2,nan_frame,lift_slip:0");
  EXPECT_FALSE(r.all);
  ASSERT_EQ(r.rates.size(), 3u);
  EXPECT_EQ(r.rates[0].first, FaultKind::kDroppedFrame);
  EXPECT_DOUBLE_EQ(r.rates[0].second, 0.2);
  EXPECT_EQ(r.rates[1].first, FaultKind::kNanFrame);
  EXPECT_DOUBLE_EQ(r.rates[1].second, 1.0);
  EXPECT_DOUBLE_EQ(r.rates[2].second, 0.0);
  EXPECT_EQ(ParseFaultRates(r.ToString()).rates, r.rates);
  EXPECT_TRUE(ParseFaultRates("all").all);
  for (const FaultKind k : AllFaultKinds()) EXPECT_EQ(FaultKindFromString(ToString(k)), k);
}

TEST(FaultRatesTest, RejectsBadListsWithAClearMessage) {
  EXPECT_NE(ErrorOf("dropped_fram").find("unknown fault 'dropped_fram'"), std::string::npos);
  EXPECT_NE(ErrorOf("dropped_fram").find("command_refused"), std::string::npos);
  EXPECT_NE(ErrorOf("nan_frame:1.5").find("[0, 1]"), std::string::npos);
  EXPECT_NE(ErrorOf("nan_frame:x").find("[0, 1]"), std::string::npos);
  EXPECT_NE(ErrorOf("nan_frame:").find("[0, 1]"), std::string::npos);
  EXPECT_NE(ErrorOf("nan_frame,nan_frame").find("twice"), std::string::npos);
  EXPECT_NE(ErrorOf("all,nan_frame").find("combined"), std::string::npos);
  EXPECT_NE(ErrorOf("all:0.5").find("no rate"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("empty"), std::string::npos);
}

TEST(FaultRatesTest, AllDrawsExactlyOneKindPerEpisodeCoveringEveryKind) {
  std::mt19937 rng(7);
  std::map<FaultKind, int> seen;
  for (int i = 0; i < 700; ++i) {
    const std::vector<FaultKind> f = DrawFaults(ParseFaultRates("all"), rng);
    ASSERT_EQ(f.size(), 1u);
    ++seen[f[0]];
  }
  EXPECT_EQ(seen.size(), AllFaultKinds().size());
  for (const auto& [kind, n] : seen) EXPECT_GT(n, 60) << ToString(kind);  // about 100 each
}

TEST(FaultRatesTest, RatesAreDrawnIndependently) {
  std::mt19937 rng(3);
  const FaultRates r = ParseFaultRates("half_frame:0.25,object_pushed:0");
  int half = 0;
  for (int i = 0; i < 2000; ++i) {
    for (const FaultKind k : DrawFaults(r, rng)) {
      EXPECT_NE(k, FaultKind::kObjectPushed);
      half += k == FaultKind::kHalfFrame;
    }
  }
  EXPECT_NEAR(half / 2000.0, 0.25, 0.03);
}

}  // namespace
}  // namespace kg
