#include "gaitswarm/report/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitswarm::report {
namespace {

TEST(Csv, HeaderAndRows) {
  const auto t = parse_csv("a,b,c\n1,2,3\n4,5,6\n");
  ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][2], "6");
  EXPECT_FALSE(t.torn_last_line);
  EXPECT_EQ(t.skipped_rows, 0u);
  EXPECT_EQ(t.column("b"), 1u);
  EXPECT_FALSE(t.column("z"));
}

TEST(Csv, TornLastLineIsDropped) {
  const auto t = parse_csv("a,b\n1,2\n3,4\n5,0.12");  // writer killed in the middle of "0.125"
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_TRUE(t.torn_last_line);
  EXPECT_EQ(t.skipped_rows, 0u);
}

TEST(Csv, TornInsideQuotedField) {
  const auto t = parse_csv("a,b\n1,\"x\n2,\"unterminated");
  // The quote of row 2 is never closed: everything after it is one torn record.
  EXPECT_EQ(t.rows.size(), 0u);
  EXPECT_TRUE(t.torn_last_line);
}

TEST(Csv, HeaderOnlyAndEmpty) {
  EXPECT_TRUE(parse_csv("").header.empty());
  EXPECT_FALSE(parse_csv("").torn_last_line);
  const auto h = parse_csv("a,b\n");
  EXPECT_EQ(h.header.size(), 2u);
  EXPECT_TRUE(h.rows.empty());
  const auto torn_header = parse_csv("a,b");
  EXPECT_TRUE(torn_header.header.empty());
  EXPECT_TRUE(torn_header.torn_last_line);
}

TEST(Csv, WrongFieldCountIsSkippedAndCounted) {
  const auto t = parse_csv("a,b\n1,2\n1,2,3\n4\n5,6\n");
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.skipped_rows, 2u);
}

TEST(Csv, QuotesCrlfAndBlankLines) {
  const auto t = parse_csv("name,v\r\n\"a,b\",1\r\n\r\n\"say \"\"hi\"\"\",2\r\n");
  ASSERT_EQ(t.header, (std::vector<std::string>{"name", "v"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], "a,b");
  EXPECT_EQ(t.rows[1][0], "say \"hi\"");
  EXPECT_EQ(t.rows[1][1], "2");
  EXPECT_FALSE(t.torn_last_line);
}

TEST(Csv, Numbers) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("-2e-3"), -2e-3);
  EXPECT_EQ(parse_number("+3"), 3.0);
  EXPECT_EQ(parse_number(" 4 "), 4.0);
  EXPECT_EQ(parse_number("0.10000000000000001"), 0.1);
  EXPECT_TRUE(std::isinf(*parse_number("inf")));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("1.2.3"));
  EXPECT_FALSE(parse_number("12abc"));
  EXPECT_FALSE(parse_number("x"));
}

TEST(Csv, MissingFileThrowsInputError) {
  EXPECT_THROW(read_csv("/nonexistent/dir/file.csv"), InputError);
}

}  // namespace
}  // namespace gaitswarm::report
