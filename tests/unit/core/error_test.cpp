// one_line: a message that echoes user text stays one line on the terminal.
#include "engine/core/error.h"

#include <gtest/gtest.h>

namespace sar {
namespace {

TEST(OneLine, ControlCharactersBecomeEscapes) {
  EXPECT_EQ(one_line("name 'evil\nwalls: []\n#'"), "name 'evil\\nwalls: []\\n#'");
  EXPECT_EQ(one_line("a\tb\rc"), "a\\tb\\rc");
  EXPECT_EQ(one_line(std::string("bell\a del\x7f nul") + '\0' + "end"),
            "bell\\x07 del\\x7f nul\\x00end");
}

TEST(OneLine, PrintableTextAndUtf8AreKept) {
  EXPECT_EQ(one_line("ok: paper_room.yaml:3 (0.5 m) \xc3\xa9t\xc3\xa9"),
            "ok: paper_room.yaml:3 (0.5 m) \xc3\xa9t\xc3\xa9");
}

}  // namespace
}  // namespace sar
