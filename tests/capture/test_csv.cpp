#include <gtest/gtest.h>

#include "capture/csv.h"

namespace speechface::capture {
namespace {

TEST(Csv, QuotedFieldsCommentsAndBlankLines) {
  const CsvTable t = parse_csv(
      "# a comment\n"
      "take,sentence,repetition\n"
      "\n"
      "a1,\"Pizzerias are convenient, for a quick lunch\",1\r\n"
      "a2,\"She said \"\"hi\"\"\",2\n",
      "takes.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "Pizzerias are convenient, for a quick lunch");
  EXPECT_EQ(t.rows[1][1], "She said \"hi\"");
  EXPECT_EQ(t.line_numbers[0], 4);
  EXPECT_EQ(t.integer(1, t.require_column("repetition")), 2);
  EXPECT_EQ(t.column("absent"), -1);
}

TEST(Csv, ErrorsNameFileAndLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "x.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "x.csv:3: 1 fields where the header has 2");
  }
  const CsvTable t = parse_csv("a,b\n1,zz\n2,inf\n", "y.csv");
  try {
    t.number(0, 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "y.csv:2: column 'b': 'zz' is not a number");
  }
  EXPECT_THROW(t.number(1, 1), std::runtime_error);
  EXPECT_THROW(parse_csv("", "z.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("a\n\"open\n", "q.csv"), std::runtime_error);
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), std::runtime_error);
  EXPECT_THROW(t.require_column("c"), std::runtime_error);
}

TEST(Csv, FieldQuoting) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
}

}  // namespace
}  // namespace speechface::capture
