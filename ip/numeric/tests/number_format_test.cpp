// SPDX-License-Identifier: Apache-2.0
// The run-time format selection: names round-trip through parse_format,
// unknown names are refused, and dispatch_format picks the C++ type whose
// NumberFormat carries that name.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "gfx/numeric/number_format.h"

namespace gfx::numeric {
namespace {

TEST(NumberFormatNames, FormatNameAndParseFormatRoundTrip) {
  for (Format f : {Format::float18, Format::float32, Format::float64}) {
    Format parsed = f == Format::float18 ? Format::float64 : Format::float18;
    ASSERT_TRUE(parse_format(format_name(f), parsed)) << format_name(f);
    EXPECT_EQ(parsed, f);
  }
  EXPECT_EQ(format_name(Format::float18), "float18");
  EXPECT_EQ(format_name(Format::float32), "float32");
  EXPECT_EQ(format_name(Format::float64), "double");
}

TEST(NumberFormatNames, UnknownNamesAreRefusedAndLeaveTheOutputAlone) {
  for (const char* bad : {"", "float16", "Float18", "float64", "double ", " float32", "fp18", "float"}) {
    Format out = Format::float32;
    EXPECT_FALSE(parse_format(bad, out)) << '"' << bad << '"';
    EXPECT_EQ(out, Format::float32);
  }
}

TEST(NumberFormatNames, DispatchPicksTheTypeWithThatName) {
  for (Format f : {Format::float18, Format::float32, Format::float64}) {
    const std::string name = dispatch_format(f, [](auto tag) {
      using T = typename decltype(tag)::type;
      return std::string(NumberFormat<T>::name);
    });
    EXPECT_EQ(name, format_name(f));
  }
  const bool is_float18 = dispatch_format(Format::float18, [](auto tag) {
    return std::is_same_v<typename decltype(tag)::type, Float18>;
  });
  EXPECT_TRUE(is_float18);
}

}  // namespace
}  // namespace gfx::numeric
