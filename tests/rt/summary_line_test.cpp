// The machine-readable summary lines: what is written reads back the same,
// values never carry blanks, the human text is expanded from the same
// fields, and a missing key or a wrong type is one clear error line.
#include <gtest/gtest.h>

#include "rt/core/summary_line.h"

namespace {

using hrp2::rt::SummaryFields;
using hrp2::rt::SummaryLine;

TEST(SummaryFields, WritesOneLineInTheOrderGivenAndReadsItBack) {
  SummaryFields f;
  f.add("ticks", std::uint64_t{400});
  f.add("minflt", -1L);
  f.add("wake_p99_us", 12.345, 1);
  f.add("mode", "tracking");
  f.add("fell", false);
  f.add("reason", "two words\tand a tab");
  f.add("empty", "");
  f.add("ticks", 5);  // a key given twice keeps its first value
  EXPECT_EQ(f.line("RTSUMMARY"),
            "RTSUMMARY ticks=400 minflt=-1 wake_p99_us=12.3 mode=tracking fell=0 reason=two_words_and_a_tab empty=-");
  auto l = SummaryLine::parse(f.line("RTSUMMARY") + "\n", "RTSUMMARY");
  ASSERT_TRUE(l) << l.error().message;
  EXPECT_EQ(*l->integer("ticks"), 400);
  EXPECT_EQ(*l->integer("minflt"), -1);
  EXPECT_DOUBLE_EQ(*l->number("wake_p99_us"), 12.3);
  EXPECT_DOUBLE_EQ(*l->number("ticks"), 400.0);
  EXPECT_EQ(*l->text("mode"), "tracking");
  EXPECT_FALSE(*l->flag("fell"));
  EXPECT_EQ(l->items().size(), 7u);
}

TEST(SummaryFields, ExpandsTheHumanTextFromTheSameValues) {
  SummaryFields f;
  f.add("seconds", 2.0, 1);
  f.add("ticks", 400);
  EXPECT_EQ(f.expand("ran {seconds} s, {ticks} ticks"), "ran 2.0 s, 400 ticks");
  EXPECT_EQ(f.expand("{nosuch} and { unclosed"), "{?nosuch} and { unclosed");
}

TEST(SummaryLine, SaysWhichKeyIsMissingOrOfTheWrongType) {
  auto l = SummaryLine::parse("MPCSUMMARY cycles=12 mode=hold lag=x big=99999999999999999999 half=0.5", "MPCSUMMARY");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->integer("solve_ms").error().message, "MPCSUMMARY: no key 'solve_ms'");
  EXPECT_EQ(l->number("lag").error().message, "MPCSUMMARY: lag='x' is not a finite number");
  EXPECT_EQ(l->integer("half").error().message, "MPCSUMMARY: half='0.5' is not an integer");
  EXPECT_FALSE(l->integer("big").ok());  // beyond int64
  EXPECT_EQ(l->flag("cycles").error().message, "MPCSUMMARY: cycles='12' is not 0 or 1");
  EXPECT_FALSE(l->text("nosuch").ok());
}

TEST(SummaryLine, RefusesWhatIsNotASummaryLine) {
  EXPECT_FALSE(SummaryLine::parse("RTSUMMARYX ticks=1", "RTSUMMARY").ok());
  EXPECT_FALSE(SummaryLine::parse("hrp2-rt summary: 2 s", "RTSUMMARY").ok());
  EXPECT_EQ(SummaryLine::parse("RTSUMMARY ticks", "RTSUMMARY").error().message,
            "RTSUMMARY: item 'ticks' is not key=value");
  EXPECT_FALSE(SummaryLine::parse("RTSUMMARY =3", "RTSUMMARY").ok());
  EXPECT_FALSE(SummaryLine::parse("RTSUMMARY a=", "RTSUMMARY").ok());
  EXPECT_EQ(SummaryLine::parse("RTSUMMARY Ticks=3", "RTSUMMARY").error().message,
            "RTSUMMARY: key 'Ticks' is not [a-z0-9_]");
  EXPECT_EQ(SummaryLine::parse("RTSUMMARY a=1 a=2", "RTSUMMARY").error().message, "RTSUMMARY: key 'a' given twice");
  auto empty = SummaryLine::parse("SIMSUMMARY", "SIMSUMMARY");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->items().empty());
}

TEST(SummaryLine, FindsTheLastLineOfAProcesssOutput) {
  const std::string out =
      "hrp2-rt summary: 1.0 s\n  mode tracking\nRTSUMMARY ticks=1\nnoise RTSUMMARY ticks=7\nRTSUMMARY ticks=2 mode=hold\n";
  auto l = SummaryLine::find(out, "RTSUMMARY");
  ASSERT_TRUE(l) << l.error().message;
  EXPECT_EQ(*l->integer("ticks"), 2);
  auto none = SummaryLine::find("hrp2-rt: --rate: not in range\n", "RTSUMMARY");
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().message, "RTSUMMARY: no RTSUMMARY line in the output");
  // Without a trailing newline, too.
  EXPECT_TRUE(SummaryLine::find("x\nSIMSUMMARY fell=0", "SIMSUMMARY").ok());
}

TEST(SummaryLine, APrefixedGroupReadsLikeItsOwnLine) {
  auto l = SummaryLine::parse("MPCSUMMARY cycles=50 robot_ticks=400 robot_mode=tracking robot_=1", "MPCSUMMARY");
  ASSERT_TRUE(l);
  const SummaryLine robot = l->withPrefix("robot_");
  EXPECT_EQ(*robot.integer("ticks"), 400);
  EXPECT_EQ(*robot.text("mode"), "tracking");
  EXPECT_FALSE(robot.has("cycles"));
  EXPECT_EQ(robot.items().size(), 2u);
  EXPECT_EQ(robot.integer("cycles").error().message, "MPCSUMMARY (robot_*): no key 'cycles'");
}

}  // namespace
