#include "topocover/core/json_text.h"

#include <gtest/gtest.h>

namespace topocover {
namespace {

TEST(JsonText, WritesBytesThatAreNotUtf8AsTheReplacementCharacter) {
  // A Latin-1 file name: 0xE9 is "é" there and no UTF-8 at all.
  const nlohmann::json j = {{"video", "/data/caf\xE9.avi"}};
  EXPECT_THROW(static_cast<void>(j.dump()), nlohmann::json::type_error);
  EXPECT_EQ(JsonText(j), "{\"video\":\"/data/caf\xEF\xBF\xBD.avi\"}");
}

TEST(JsonText, LeavesUtf8AsItIs) {
  const nlohmann::json j = {{"video", "/data/caf\xC3\xA9.avi"}, {"C", 0.5}};
  EXPECT_EQ(JsonText(j), j.dump());
  EXPECT_EQ(JsonText(j, 2), j.dump(2));
}

}  // namespace
}  // namespace topocover
