// CSV read by column name: any order, extra columns ignored, missing ones named,
// numbers that are wholly numbers.
#include "topocover/core/csv_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace topocover {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(CsvTable, ColumnsAreFoundByNameInAnyOrder) {
  const std::string f = Write("topocover_csv_order.csv",
                              "frame,y_mm,extra,x_mm\n1,20.5,zz,10\n2,21,yy,11\n");
  Result<CsvTable> t = ReadCsvColumns(f, {{"x_mm"}, {"y_mm"}});
  ASSERT_TRUE(t.ok()) << t.error().ToString();
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_DOUBLE_EQ(*t->Number(0, 0), 10);
  EXPECT_DOUBLE_EQ(*t->Number(0, 1), 20.5);
  EXPECT_EQ(t->lines[1], 3);
}

TEST(CsvTable, AMissingColumnIsNamed) {
  const std::string f = Write("topocover_csv_missing.csv", "t_s,x_mm\n0,1\n");
  Result<CsvTable> t = ReadCsvColumns(f, {{"t_s"}, {"x_mm"}, {"y_mm"}});
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("'y_mm'"), std::string::npos) << t.error().ToString();
  EXPECT_EQ(t.error().source, f);
}

TEST(CsvTable, AnOptionalColumnMayBeAbsent) {
  const std::string f = Write("topocover_csv_optional.csv", "a\n1\n");
  Result<CsvTable> t = ReadCsvColumns(f, {{"a"}, {"b", false}});
  ASSERT_TRUE(t.ok());
  EXPECT_FALSE(t->present[1]);
  EXPECT_FALSE(t->OptionalNumber(0, 1)->has_value());
}

TEST(CsvTable, NumbersAreWholeAndFinite) {
  const std::string f =
      Write("topocover_csv_numbers.csv", "a\n12abc\nnan\n1e300\n\"7\"\n");
  Result<CsvTable> t = ReadCsvColumns(f, {{"a"}});
  ASSERT_TRUE(t.ok());
  Result<double> bad = t->Number(0, 0);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'12abc'"), std::string::npos);
  EXPECT_EQ(bad.error().line, 2);
  EXPECT_FALSE(t->Number(1, 0).ok());
  EXPECT_DOUBLE_EQ(*t->Number(2, 0), 1e300);
  EXPECT_DOUBLE_EQ(*t->Number(3, 0), 7);  // quoted
}

TEST(CsvTable, AnEmptyFileOrARaggedRowIsAnError) {
  EXPECT_FALSE(ReadCsvColumns(Write("topocover_csv_empty.csv", ""), {{"a"}}).ok());
  Result<CsvTable> r =
      ReadCsvColumns(Write("topocover_csv_ragged.csv", "a,b\n1,2\n3\n"), {{"a"}, {"b"}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().ToString().find("topocover_csv_ragged.csv"), std::string::npos)
      << r.error().ToString();
  EXPECT_FALSE(ReadCsvColumns("/nonexistent.csv", {{"a"}}).ok());
}

}  // namespace
}  // namespace topocover
