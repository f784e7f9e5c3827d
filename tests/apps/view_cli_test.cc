// topocover view / edit / env as a user runs them: what they write, and the errors
// they give for inputs a user can get wrong. The pages themselves are tested in a
// browser (tests/web).
#include "cli_runner.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace topocover {
namespace {

namespace fs = std::filesystem;
using testing::Topocover;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("topocover_view_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(ViewCli, SimOutWritesAReportThatViewRebuildsFromRunJson) {
  const fs::path dir = Scratch("report");
  ASSERT_EQ(Topocover("sim --out " + (dir / "run").string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "run" / "report.html"));
  const auto r = Topocover("view " + (dir / "run" / "run.json").string() + " --out " +
                           (dir / "again.html").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(fs::file_size(dir / "again.html"),
            fs::file_size(dir / "run" / "report.html"));
}

TEST(ViewCli, NeedsAnOutputOrServe) {
  const auto r = Topocover("view nothing.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--out FILE or --serve"), std::string::npos) << r.out;
}

TEST(ViewCli, NamesAMissingFileAJsonErrorAndAMissingKey) {
  const fs::path dir = Scratch("bad");
  auto r = Topocover("view " + (dir / "absent.json").string() + " --out x.html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("absent.json"), std::string::npos) << r.out;

  Write(dir / "broken.json", "{\"trace\": [");
  r = Topocover("view " + (dir / "broken.json").string() + " --out x.html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("broken.json: not valid JSON"), std::string::npos) << r.out;

  Write(dir / "old.json", R"({"trace": [{"x": 1, "y": 1, "step": 0}]})");
  r = Topocover("view " + (dir / "old.json").string() + " --out " +
                (dir / "o.html").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("'world' is missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "o.html"));

  Write(dir / "outside.json",
        R"({"world": {"width": 5, "height": 5, "cells": "o25"},
            "trace": [{"x": 1, "y": 1, "step": 0}, {"x": 9, "y": 1, "step": 1}]})");
  r = Topocover("view " + (dir / "outside.json").string() + " --out x.html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("trace[1] is outside the world"), std::string::npos) << r.out;
}

TEST(EnvCli, PrintsTheCanonicalTextAndCounts) {
  const fs::path dir = Scratch("env");
  Write(dir / "room.env", "# a comment\nsize 10 8   # trailing\ncircle 5 4 1\n");
  const auto r = Topocover("env " + (dir / "room.env").string() + " --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(
      j["canonical"],
      "# topocover environment (docs/environment-format.md)\nsize 10 8\ncircle 5 4 1\n");
  EXPECT_EQ(j["shapes"].size(), 1u);
  EXPECT_EQ(j["grid"]["width"], 10);
  // 32 border cells and the disc's 4 cells around (5, 4).
  EXPECT_EQ(j["obstacle_cells"], 36);
}

TEST(EnvCli, AParseErrorNamesFileLineAndColumn) {
  const fs::path dir = Scratch("env_bad");
  Write(dir / "bad.env", "size 10 10\nline 1 2 3\n");
  const auto r = Topocover("env " + (dir / "bad.env").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad.env:2:11: 'line' takes 4 arguments"), std::string::npos)
      << r.out;
}

TEST(EnvCli, RandomEnvironmentsAreSeededAndParse) {
  const auto a = Topocover("env --random 7 --side 80", false);
  const auto b = Topocover("env --random 7 --side 80", false);
  ASSERT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("size 80 80"), std::string::npos);
  const fs::path dir = Scratch("env_random");
  Write(dir / "r.env", a.out);
  EXPECT_EQ(Topocover("env " + (dir / "r.env").string()).exit_code, 0);
  EXPECT_EQ(Topocover("env --random 7 --side 2").exit_code, 2);
  EXPECT_EQ(Topocover("env").exit_code, 2);
}

TEST(EditCli, WritesAnEditorAndNamesAMissingFile) {
  const fs::path dir = Scratch("edit");
  EXPECT_EQ(Topocover("edit --out " + (dir / "e.html").string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "e.html"));
  const auto r = Topocover("edit " + (dir / "none.env").string() + " --out e.html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("none.env"), std::string::npos) << r.out;
  // A comment in another encoding (a Latin-1 byte): the editor opens it, the byte
  // shown as U+FFFD.
  Write(dir / "latin1.env", "# caf\xe9\nsize 20 20\nline 1 1 9 9\n");
  EXPECT_EQ(Topocover("edit " + (dir / "latin1.env").string() + " --out " +
                      (dir / "l.html").string())
                .exit_code,
            0);
  std::ifstream page(dir / "l.html");
  const std::string html((std::istreambuf_iterator<char>(page)), {});
  EXPECT_NE(html.find("caf\xef\xbf\xbd"), std::string::npos);
  EXPECT_NE(html.find("line 1 1 9 9"), std::string::npos);
}

}  // namespace
}  // namespace topocover
