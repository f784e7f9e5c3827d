// The trial log: what the writer writes, the reader reads back; a log cut short is
// still read, from its samples; lines that are not a log's are named.
#include "topocover/khepera/trial_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace topocover::khepera {
namespace {

namespace fs = std::filesystem;

fs::path Temp(const std::string& name) { return fs::temp_directory_path() / name; }

KheperaRobot::SensorSample At(double x, double y) {
  KheperaRobot::SensorSample s;
  s.distances.resize(8);
  s.odometry = {x, y, 0.0};
  return s;
}

TEST(TrialLog, WhatIsWrittenIsReadBack) {
  const fs::path p = Temp("topocover_trial_log_roundtrip.jsonl");
  {
    TrialLogWriter w;
    ASSERT_TRUE(w.Open(p.string()).ok());
    w.Write({{"type", "start"}, {"port", "/dev/null"}});
    ExchangeRecord r;
    r.command = "H";
    r.reply = std::string("h,1\x01");
    w.Write(TrialLogWriter::Exchange(r));
    w.Write(TrialLogWriter::Sample(0.1, At(0, 0)));
    w.Write(TrialLogWriter::State(0.2, 1, "boundary", "forward", "start"));
    w.Write(TrialLogWriter::Sample(0.3, At(30, 40)));
    w.Write({{"type", "end"},
             {"reason", "coverage complete"},
             {"finished", true},
             {"encoder_path_mm", 51.0},
             {"duration_s", 2.5}});
  }
  Result<TrialLogSummary> s = ReadTrialLog(p.string());
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  EXPECT_TRUE(s->finished);
  EXPECT_FALSE(s->partial);
  EXPECT_EQ(s->encoder_path_mm, 51.0);
  EXPECT_EQ(s->duration_s, 2.5);
  EXPECT_EQ(s->reason, "coverage complete");
  ASSERT_EQ(s->odometry_mm.size(), 2u);
  EXPECT_EQ(s->odometry_mm[1].x, 30.0);
  // A byte that is not printable is written as \xNN.
  std::ifstream in(p);
  std::string all((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(all.find("h,1\\\\x01"), std::string::npos) << all;
}

TEST(TrialLog, ALogWithoutItsEndIsSummedFromItsSamples) {
  const fs::path p = Temp("topocover_trial_log_partial.jsonl");
  {
    TrialLogWriter w;
    ASSERT_TRUE(w.Open(p.string()).ok());
    w.Write({{"type", "start"}});
    w.Write(TrialLogWriter::Sample(0.1, At(0, 0)));
    w.Write(TrialLogWriter::Sample(0.2, At(30, 40)));  // 50 mm
    w.Write(TrialLogWriter::Sample(0.3, At(30, 0)));   // 40 mm
  }
  Result<TrialLogSummary> s = ReadTrialLog(p.string());
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->partial);
  EXPECT_DOUBLE_EQ(s->encoder_path_mm, 90.0);
}

TEST(TrialLog, ErrorsNameTheFileAndTheLine) {
  const fs::path p = Temp("topocover_trial_log_bad.jsonl");
  std::ofstream(p) << "{\"type\": \"start\"}\nnot json\n";
  Result<TrialLogSummary> s = ReadTrialLog(p.string());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().source, p.string());
  EXPECT_EQ(s.error().line, 2);
  std::ofstream(p)
      << "{\"type\": \"sample\", \"odometry\": {\"x_mm\": 1, \"y_mm\": 2}}\n";
  EXPECT_FALSE(ReadTrialLog(p.string()).ok()) << "no start record";
  EXPECT_FALSE(ReadTrialLog("/nonexistent/trial.jsonl").ok());
  TrialLogWriter w;
  EXPECT_FALSE(w.Open("/nonexistent/dir/trial.jsonl").ok());
}

TEST(TrialLog, ALastRecordCutByAKillIsTheEndOfTheLog) {
  // Every record ends in a newline: one without it, not JSON, was being written when
  // the run was killed; the log before it is read as a log without its end.
  const fs::path p = Temp("topocover_trial_log_torn.jsonl");
  std::ofstream(p) << "{\"type\": \"start\"}\n"
                   << R"({"type": "sample", "odometry": {"x_mm": 0, "y_mm": 0}})"
                   << "\n"
                   << R"({"type": "sample", "odometry": {"x_mm": 30, "y_mm": 40}})"
                   << "\n"
                   << R"({"type": "sample", "odometry": {"x_mm)";
  Result<TrialLogSummary> s = ReadTrialLog(p.string());
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  EXPECT_TRUE(s->partial);
  EXPECT_DOUBLE_EQ(s->encoder_path_mm, 50.0);
  // A broken line with its newline is damage, not a cut.
  std::ofstream(p) << "{\"type\": \"start\"}\n{\"type\": \"sam\n";
  EXPECT_FALSE(ReadTrialLog(p.string()).ok());
}

TEST(TrialLog, FieldsOfTheWrongTypeOrOutOfRangeAreErrorsNamingTheLine) {
  const fs::path p = Temp("topocover_trial_log_types.jsonl");
  const std::string start = "{\"type\": \"start\"}\n";
  struct Case {
    std::string line, says;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"type": "sample", "odometry": 5})", "odometry"},
           {R"({"type": "sample", "odometry": {"x_mm": "1", "y_mm": 2}})", "odometry"},
           {R"({"type": "sample", "odometry": {"x_mm": 1e300, "y_mm": 2}})", "1e7 mm"},
           {R"({"type": "end", "encoder_path_mm": -50})", "encoder_path_mm"},
           {R"({"type": "end", "encoder_path_mm": 1e300})", "encoder_path_mm"},
           {R"({"type": "end", "encoder_path_mm": 100, "duration_s": "long"})",
            "duration_s"},
           {R"({"type": "end", "encoder_path_mm": 100, "reason": 7})", "reason"},
           {R"({"type": "end", "encoder_path_mm": 100, "finished": "yes"})", "finished"},
           {R"({"type": 12})", "type"}}) {
    std::ofstream(p) << start << c.line << "\n";
    Result<TrialLogSummary> s = ReadTrialLog(p.string());
    ASSERT_FALSE(s.ok()) << c.line;
    EXPECT_EQ(s.error().line, 2) << c.line;
    EXPECT_NE(s.error().message.find(c.says), std::string::npos)
        << c.line << ": " << s.error().message;
  }
}

}  // namespace
}  // namespace topocover::khepera
