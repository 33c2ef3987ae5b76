#include "uavbench/core/settings.hpp"

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

struct Tunables {
  double rate = 0.5;
  int count = 3;
  bool flag = false;
  std::string mode = "fast";
  std::string file;
  Settings settings;
  Tunables() {
    settings.declare("rate", &rate, "a rate", 0.0, 1.0);
    settings.declare("count", &count, "a count", 1, 10);
    settings.declare("flag", &flag, "a flag");
    settings.declare("mode", &mode, "a mode", {"fast", "slow"});
    settings.declare_text("file", &file, "a file");
  }
};

TEST(SettingsTest, SetsEveryKindByString) {
  Tunables t;
  t.settings.assign("rate=0.25");
  t.settings.set("count", "7");
  t.settings.set("flag", "true");
  t.settings.set("mode", "slow");
  EXPECT_EQ(t.rate, 0.25);
  EXPECT_EQ(t.count, 7);
  EXPECT_TRUE(t.flag);
  EXPECT_EQ(t.mode, "slow");
  EXPECT_EQ(t.settings.get("rate"), "0.25");
  t.settings.assign("file=runs/a=b/path.csv");  // only the first '=' separates
  EXPECT_EQ(t.file, "runs/a=b/path.csv");
}

TEST(SettingsTest, RefusesUnknownMalformedAndOutOfRangeValuesWithoutChangingThem) {
  Tunables t;
  EXPECT_THROW(t.settings.set("speed", "1"), InputError);
  EXPECT_THROW(t.settings.set("rate", "1.5"), InputError);
  EXPECT_THROW(t.settings.set("rate", "nan"), InputError);
  EXPECT_THROW(t.settings.set("count", "3.5"), InputError);
  EXPECT_THROW(t.settings.set("flag", "yes"), InputError);
  EXPECT_THROW(t.settings.set("mode", "medium"), InputError);
  EXPECT_THROW(t.settings.assign("rate"), InputError);
  EXPECT_EQ(t.rate, 0.5);
  EXPECT_EQ(t.count, 3);
}

TEST(SettingsTest, RemembersWhichEntriesWereSetEvenToTheirDefault) {
  Tunables t;
  EXPECT_FALSE(t.settings.was_set("rate"));
  EXPECT_THROW(t.settings.set("rate", "1.5"), InputError);
  EXPECT_FALSE(t.settings.was_set("rate"));  // a refused value sets nothing
  t.settings.set("rate", "0.5");             // the default, but given
  t.settings.assign("count=3");
  EXPECT_TRUE(t.settings.was_set("rate"));
  EXPECT_TRUE(t.settings.was_set("count"));
  EXPECT_FALSE(t.settings.was_set("flag"));
  EXPECT_FALSE(t.settings.was_set("speed"));
}

TEST(SettingsTest, ErrorNamesTheOwnerTheSettingAndTheRange) {
  Tunables t;
  try {
    t.settings.set("rate", "2", "planner sst");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "planner sst: setting 'rate': 2 is outside [0, 1]");
  }
}

}  // namespace
}  // namespace uavbench
