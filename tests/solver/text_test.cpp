// Numbers and CSV fields as text (solver/core/text.hpp), shared by every module: what is
// written reads back exactly.
#include "solver/core/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace broach {
namespace {

// The shortest round-trip text of a double reads back as that double, bit for bit.
TEST(NumberText, ExactTextReadsBackAsTheSameDouble) {
  for (double v : {0.06, 1e-7, 0.1 + 0.2, 18.5, -3.0e300, 5e-324, std::nextafter(1.0, 2.0)}) {
    const auto back = parse_number(exact_text(v));
    ASSERT_TRUE(back) << exact_text(v);
    EXPECT_EQ(*back, v) << exact_text(v);
  }
  EXPECT_EQ(exact_text(0.06), "0.06");
  EXPECT_EQ(exact_text(std::numeric_limits<double>::quiet_NaN()), "nan");
}

// A whole field or nothing: a leading '+', no spaces, no trailing characters, no hex;
// parse_finite refuses "nan" and "inf" and numbers out of range.
TEST(NumberText, ParseNumberTakesWholeFieldsOnly) {
  EXPECT_EQ(parse_number("+2.5"), 2.5);
  EXPECT_EQ(parse_number("-1e3"), -1000.0);
  for (const char* bad : {"", "+", " 1", "1 ", "1,5", "0x10", "1e", "abc", "++1"})
    EXPECT_FALSE(parse_number(bad)) << "'" << bad << "'";
  EXPECT_TRUE(parse_number("nan"));
  EXPECT_FALSE(parse_finite("nan"));
  EXPECT_FALSE(parse_finite("inf"));
  EXPECT_FALSE(parse_finite("1e999"));
  EXPECT_EQ(parse_finite("1e300"), 1e300);
}

// RFC 4180: a field with a comma, a quote or a line break is quoted with its quotes
// doubled, and split_csv_line reads a line of such fields back into the same fields,
// trimming spaces, tabs and the carriage return of a CRLF file.
TEST(CsvText, QuotedFieldsReadBackWhole) {
  const std::vector<std::string> fields = {"plain", "a,b", "say \"hi\"", "", "x"};
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += csv_field(fields[i]);
  }
  EXPECT_EQ(line, "plain,\"a,b\",\"say \"\"hi\"\"\",,x");
  EXPECT_EQ(split_csv_line(line), fields);
  EXPECT_EQ(split_csv_line(" 1 ,\t2,3\r"), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(split_csv_line(""), (std::vector<std::string>{""}));
  EXPECT_EQ(split_csv_line("a,"), (std::vector<std::string>{"a", ""}));
}

}  // namespace
}  // namespace broach
