#include "topocover/environment/environment_format.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace topocover {
namespace {

Error ParseError(std::string_view text) {
  Result<Environment> r = ParseEnvironment(text, "test.env");
  EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
  return r.ok() ? Error{} : r.error();
}

TEST(EnvironmentParser, ReadsEveryStatement) {
  Result<Environment> env = ParseEnvironment(
      "# a room\n"
      "size 30 20   # cells\n"
      "\n"
      "line 1.5 2 10 +2.25\n"
      "circle 15 10 3\n"
      "start 4 5 E\n",
      "room.env");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  EXPECT_EQ(env->unit, LengthUnit::kCells);
  EXPECT_EQ(env->width, 30);
  EXPECT_EQ(env->height, 20);
  ASSERT_EQ(env->shapes.size(), 2u);
  EXPECT_EQ(std::get<LineShape>(env->shapes[0]), (LineShape{1.5, 2, 10, 2.25}));
  EXPECT_EQ(std::get<CircleShape>(env->shapes[1]), (CircleShape{15, 10, 3}));
  ASSERT_TRUE(env->start.has_value());
  EXPECT_EQ(*env->start, (StartSpec{4, 5, Heading::kEast}));
  EXPECT_EQ(env->start_line, 6);
}

TEST(EnvironmentParser, DefaultsAreFiftyByFiftyWithNoStart) {
  Result<Environment> env = ParseEnvironment("\n# nothing\n", "empty.env");
  ASSERT_TRUE(env.ok());
  EXPECT_EQ(env->width, 50);
  EXPECT_EQ(env->height, 50);
  EXPECT_FALSE(env->start.has_value());
  EXPECT_TRUE(env->shapes.empty());
}

TEST(EnvironmentParser, MillimetreUnits) {
  Result<Environment> env =
      ParseEnvironment("units mm\nsize 600 550.5\ncircle 300 300 40\n", "a");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  EXPECT_EQ(env->unit, LengthUnit::kMillimetres);
  EXPECT_EQ(env->height, 550.5);
}

TEST(EnvironmentParser, CrLfLineEndingsAreAccepted) {
  Result<Environment> env = ParseEnvironment("size 10 10\r\nline 0 0 9 9\r\n", "dos.env");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  EXPECT_EQ(env->shapes.size(), 1u);
}

TEST(EnvironmentParser, LoneCrLineEndingsAreLinesToo) {
  // Old Mac files: each CR ends a line; a comment ends at its line's CR.
  Result<Environment> env =
      ParseEnvironment("# a room\rsize 12 10\rline 0 0 9 9\r\rcircle 5 5 1\r", "mac.env");
  ASSERT_TRUE(env.ok()) << env.error().ToString();
  EXPECT_EQ(env->width, 12);
  EXPECT_EQ(env->shapes.size(), 2u);
  // Errors count those lines.
  Result<Environment> bad = ParseEnvironment("size 12 10\rline 0 0 9\r", "mac.env");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().line, 2);
}

struct ErrorCase {
  const char* text;
  int line;
  int column;
  const char* says;  // a phrase the message must contain
};

class EnvironmentParserErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(EnvironmentParserErrors, NameLineColumnAndWhatWasExpected) {
  const ErrorCase& c = GetParam();
  const Error e = ParseError(c.text);
  EXPECT_EQ(e.source, "test.env");
  EXPECT_EQ(e.line, c.line) << e.ToString();
  EXPECT_EQ(e.column, c.column) << e.ToString();
  EXPECT_NE(e.message.find(c.says), std::string::npos) << e.ToString();
  EXPECT_NE(e.ToString().find("test.env:" + std::to_string(c.line)), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    AllPaths, EnvironmentParserErrors,
    ::testing::Values(
        ErrorCase{"size 10 10\nsquare 1 2 3\n", 2, 1, "unknown keyword 'square'"},
        ErrorCase{"line 1 2 3\n", 1, 11, "takes 4 arguments"},
        ErrorCase{"line 1 2 3 4 5\n", 1, 14, "takes 4 arguments"},
        ErrorCase{"circle 1 2\n", 1, 11, "takes 3 arguments"},
        ErrorCase{"size 10\n", 1, 8, "takes 2 arguments"},
        ErrorCase{"start 1 2\n", 1, 10, "takes 3 arguments"},
        ErrorCase{"line 1 two 3 4\n", 1, 8, "expected a number for y0"},
        ErrorCase{"circle 1 2 3x\n", 1, 12, "expected a number for the radius"},
        ErrorCase{"circle 1 2 nan\n", 1, 12, "expected a number"},
        ErrorCase{"line 1 2 inf 4\n", 1, 10, "expected a number for x1"},
        ErrorCase{"line 1e12 0 2e12 0\n", 1, 6, "from -1e9 to 1e9 for x0"},
        ErrorCase{"circle 1 -2e9 3\n", 1, 10, "from -1e9 to 1e9"},
        ErrorCase{"size 0 10\n", 1, 6, "between 1 and 20000"},
        ErrorCase{"size 10 20001\n", 1, 9, "between 1 and 20000"},
        ErrorCase{"size 10.5 10\n", 1, 6, "whole number of cells"},
        ErrorCase{"size -3 10\n", 1, 6, "between 1 and 20000"},
        ErrorCase{"units mm\nsize 0 10\n", 2, 6, "positive"},
        ErrorCase{"circle 5 5 -1\n", 1, 12, "must not be negative"},
        ErrorCase{"start 3 3 Q\n", 1, 11, "heading N, E, S or W"},
        ErrorCase{"size 10 10\nsize 20 20\n", 2, 1, "given twice (first on line 1)"},
        ErrorCase{"start 3 3 N\nstart 4 4 N\n", 2, 1, "given twice"},
        ErrorCase{"line 0 0 1 1\nsize 10 10\n", 2, 1, "before shapes"},
        ErrorCase{"size 10 10\nunits mm\n", 2, 1, "before every other statement"},
        ErrorCase{"units inches\n", 1, 7, "expected 'mm' or 'cells'"},
        ErrorCase{"origin 5\n", 1, 9, "takes 2 arguments"},
        ErrorCase{"origin 5 x\n", 1, 10, "expected a number for Y"},
        ErrorCase{"origin 1 2\norigin 3 4\n", 2, 1, "'origin' given twice"},
        ErrorCase{"units mm\ncircle 1 1 1\n", 1, 1, "needs a 'size W H'"},
        ErrorCase{"  \tline 1 2 3 4 # ok\n   bogus\n", 2, 4, "unknown keyword"}));

TEST(EnvironmentParser, MissingFileIsNamed) {
  Result<Environment> env = LoadEnvironmentFile("/nonexistent/dir/room.env");
  ASSERT_FALSE(env.ok());
  EXPECT_EQ(env.error().source, "/nonexistent/dir/room.env");
  EXPECT_NE(env.error().message.find("cannot open"), std::string::npos);
}

TEST(EnvironmentParser, LoadsAFileAndNamesItInErrors) {
  const auto path = std::filesystem::temp_directory_path() / "topocover_parser_test.env";
  {
    std::ofstream out(path);
    out << "size 10 10\nline 0 0 1\n";
  }
  Result<Environment> env = LoadEnvironmentFile(path.string());
  ASSERT_FALSE(env.ok());
  EXPECT_EQ(env.error().ToString().rfind(path.string() + ":2:", 0), 0u)
      << env.error().ToString();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace topocover
