// run.json as one type: what is written is read back, and a document with a key
// missing or mistyped is refused with the key's place named.
#include "run_record.h"

#include <gtest/gtest.h>

namespace topocover::cli {
namespace {

RunRecord TwoStepRun() {
  RunRecord run;
  run.env = "hand.env";
  run.planner = "topological";
  run.sensor_range = 3;
  run.world = {3, 2, "o1r4o1"};
  run.trace = {{0, 1, 0, "E", "boundary", "follow"}, {1, 2, 0, "N", "normal", "strip"}};
  run.path = {{1, 0}, {2, 0}};
  run.map =
      RunMap{{{0, 1, "joint", 1.0, 0.0, 0.0, 0.0}, {1, 2, "free", 2.0, 0.0, {}, {}}},
             {{0, 1, "open", 1.0, std::string("strip")}}};
  run.map_events = {{0, "add node", 1, std::nullopt, "joint"},
                    {1, "add edge", 1, 2, "open"}};
  run.log = std::vector<RunLogEntry>{{0, "boundary", "follow", "start"}};
  run.summary = {{"C", 1.0}, {"steps", 1}};
  return run;
}

TEST(RunRecord, WhatIsWrittenIsReadBack) {
  const RunRecord run = TwoStepRun();
  const nlohmann::json doc = ToJson(run);
  EXPECT_EQ(doc["C"], 1.0);  // the summary's keys stand beside the record's
  EXPECT_EQ(doc["world"]["cells"], "o1r4o1");
  EXPECT_EQ(doc["path"], nlohmann::json::parse("[[1, 0], [2, 0]]"));
  EXPECT_FALSE(doc["map"]["nodes"][1].contains("u"));  // not known: left out
  Result<RunRecord> back = RunRecordFromJson(doc, "doc");
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(ToJson(*back), doc);
  EXPECT_EQ(back->trace[1].heading, "N");
  EXPECT_EQ(back->map_events[1].other, 2);
  EXPECT_FALSE(back->map_events[0].other);
  EXPECT_EQ(back->summary, nlohmann::json({{"C", 1.0}, {"steps", 1}}));
}

TEST(RunRecord, ARunWithoutMapOrLogLeavesThemOut) {
  RunRecord run = TwoStepRun();
  run.map.reset();
  run.log.reset();
  run.path.clear();
  const nlohmann::json doc = ToJson(run);
  EXPECT_FALSE(doc.contains("map"));
  EXPECT_FALSE(doc.contains("map_events"));
  EXPECT_FALSE(doc.contains("log"));
  EXPECT_FALSE(doc.contains("path"));
  Result<RunRecord> back = RunRecordFromJson(doc, "doc");
  ASSERT_TRUE(back);
  EXPECT_FALSE(back->map);
  EXPECT_FALSE(back->log);
}

std::string ErrorOf(const nlohmann::json& doc) {
  Result<RunRecord> r = RunRecordFromJson(doc, "run.json");
  return r ? std::string("(read)") : r.error().ToString();
}

TEST(RunRecord, AMissingOrMistypedKeyIsNamedWithItsPlace) {
  const nlohmann::json good = ToJson(TwoStepRun());
  nlohmann::json doc = good;
  doc.erase("trace");
  EXPECT_NE(ErrorOf(doc).find("'trace' is missing or not an array"), std::string::npos);
  doc = good;
  doc["world"]["width"] = "3";
  EXPECT_NE(ErrorOf(doc).find("'world.width' is missing or not an integer"),
            std::string::npos);
  doc = good;
  doc["map"]["nodes"][1]["x"] = nullptr;
  EXPECT_NE(ErrorOf(doc).find("'map.nodes[1].x' is missing or not a number"),
            std::string::npos);
  doc = good;
  doc["trace"][1].erase("step");
  EXPECT_NE(ErrorOf(doc).find("'trace[1].step'"), std::string::npos);
  doc = good;
  doc["path"][0] = {1};
  EXPECT_NE(ErrorOf(doc).find("path[0] is not [i, j]"), std::string::npos);
  EXPECT_NE(ErrorOf(nlohmann::json::array()).find("not a JSON object"),
            std::string::npos);
}

TEST(RunRecord, TheTraceMustBeNonEmptyAndInsideTheWorld) {
  nlohmann::json doc = ToJson(TwoStepRun());
  doc["trace"][1]["x"] = 3;  // the world is 3 wide: 0 to 2
  EXPECT_NE(ErrorOf(doc).find("trace[1] is outside the world"), std::string::npos);
  doc["trace"] = nlohmann::json::array();
  EXPECT_NE(ErrorOf(doc).find("'trace' is empty"), std::string::npos);
  doc = ToJson(TwoStepRun());
  doc["world"]["height"] = 0;
  EXPECT_NE(ErrorOf(doc).find("world size 3 x 0 is out of range"), std::string::npos);
  doc = ToJson(TwoStepRun());
  doc["world"]["width"] = 4294967299LL;  // 2^32 + 3: an int would read 3
  EXPECT_NE(ErrorOf(doc).find("is out of range"), std::string::npos);
  // The cells: 3 x 2 of them, run-length coded.
  doc = ToJson(TwoStepRun());
  doc["world"]["cells"] = "o1r4";
  EXPECT_NE(ErrorOf(doc).find("codes 5 cells, not width x height = 6"),
            std::string::npos);
  doc["world"]["cells"] = "o1r4o9";
  EXPECT_NE(ErrorOf(doc).find("codes 14 cells"), std::string::npos);
  doc["world"]["cells"] = "o1x4o1";
  EXPECT_NE(ErrorOf(doc).find("at character 3"), std::string::npos);
  doc["world"]["cells"] = "o1r99999999999999999999";
  EXPECT_NE(ErrorOf(doc).find("not run-length coded"), std::string::npos);
  doc = ToJson(TwoStepRun());
  doc["trace"][1]["x"] = 4294967297LL;  // 2^32 + 1
  EXPECT_NE(ErrorOf(doc).find("trace[1] is outside the world"), std::string::npos);
}

}  // namespace
}  // namespace topocover::cli
