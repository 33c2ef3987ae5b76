#include "uavbench/core/registry.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace uavbench {
namespace testing {

// A product of this test alone, so that its registry starts empty but for
// its built-ins and the Registration below.
struct Widget {
  virtual ~Widget() = default;
  virtual int size() const = 0;
};

template <int Size>
struct FixedWidget : Widget {
  int size() const override { return Size; }
};

template <int Size>
std::unique_ptr<Widget> make_fixed() {
  return std::make_unique<FixedWidget<Size>>();
}

}  // namespace testing

template <>
struct RegistryTraits<testing::Widget> {
  static constexpr const char* kind = "widget";
  static std::vector<Registry<testing::Widget>::Entry> builtins() {
    return {{"small", "one", testing::make_fixed<1>, {}}, {"large", "ten", testing::make_fixed<10>, {{"k", "v"}}}};
  }
};

namespace testing {
namespace {

using WidgetRegistry = Registry<Widget>;

// Runs before main(), after the built-ins.
const Registration<Widget> kAddedBeforeMain{{"added", "from a static object", make_fixed<5>}};

std::string add_error(WidgetRegistry::Entry entry) {
  try {
    WidgetRegistry::instance().add(std::move(entry));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RegistryTest, BuiltInsComeFirstThenAdditionsInOrder) {
  const std::vector<std::string> names = WidgetRegistry::instance().names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "small");
  EXPECT_EQ(names[1], "large");
  EXPECT_EQ(names[2], "added");
  EXPECT_EQ(WidgetRegistry::instance().entries().size(), names.size());
}

TEST(RegistryTest, FindReturnsTheEntryWithItsFactoryAndDefaults) {
  const WidgetRegistry::Entry& large = WidgetRegistry::instance().find("large");
  EXPECT_EQ(large.summary, "ten");
  EXPECT_EQ(large.make()->size(), 10);
  ASSERT_EQ(large.defaults.size(), 1u);
  EXPECT_EQ(large.defaults[0], (Setting{"k", "v"}));
  EXPECT_TRUE(WidgetRegistry::instance().find("small").defaults.empty());
}

TEST(RegistryTest, ARegistrationObjectAddsItsEntryBeforeMain) {
  EXPECT_EQ(WidgetRegistry::instance().find("added").make()->size(), 5);
}

TEST(RegistryTest, AnUnknownNameIsAnInputErrorNamingTheKindAndTheKnownNames) {
  try {
    WidgetRegistry::instance().find("medium");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("unknown widget 'medium' (known: small, large, added", 0), 0u) << message;
  }
}

TEST(RegistryTest, AddRefusesATakenOrEmptyName) {
  const std::size_t before = WidgetRegistry::instance().entries().size();
  EXPECT_EQ(add_error({"small", "again", make_fixed<2>}), "widget 'small' is already registered");
  EXPECT_EQ(add_error({"", "nameless", make_fixed<2>}), "cannot register a widget without a name");
  EXPECT_EQ(WidgetRegistry::instance().entries().size(), before);
}

TEST(RegistryTest, AddAppendsAtTheEnd) {
  WidgetRegistry::instance().add({"appended", "at the end", make_fixed<7>});
  EXPECT_EQ(WidgetRegistry::instance().names().back(), "appended");
  EXPECT_EQ(WidgetRegistry::instance().find("appended").make()->size(), 7);
}

}  // namespace
}  // namespace testing
}  // namespace uavbench
