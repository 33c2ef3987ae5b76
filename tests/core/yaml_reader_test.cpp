#include "uavbench/core/yaml_reader.hpp"

#include <string>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

// The message of the InputError that loading `text` as file "f.yaml" throws, or "".
std::string load_error(const std::string& text) {
  try {
    YamlReader("f.yaml").load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReaderTest, OneDocumentLoadsWithOrWithoutItsMarkers) {
  EXPECT_EQ(YamlReader("f.yaml").load("a: 1\n")["a"].Scalar(), "1");
  EXPECT_EQ(YamlReader("f.yaml").load("---\na: 1\n")["a"].Scalar(), "1");
  EXPECT_EQ(YamlReader("f.yaml").load("# a comment\n---\na: 1\n...\n")["a"].Scalar(), "1");
  EXPECT_TRUE(YamlReader("f.yaml").load("").IsNull());
  EXPECT_TRUE(YamlReader("f.yaml").load("# only a comment\n").IsNull());
}

// yaml-cpp's Load reads the first document and drops the rest without a
// word: a scene whose second half was silently ignored (issue 44).
TEST(YamlReaderTest, ASecondDocumentIsRefusedAtItsMarkersLine) {
  EXPECT_EQ(load_error("a: 1\n---\nb: 2\n"),
            "f.yaml:2: a second YAML document begins here; the file must hold one (remove the '---' or '...' and what "
            "follows, or merge it into the first)");
  EXPECT_EQ(load_error("---\na: 1\n---\nb: 2\n").rfind("f.yaml:3: a second YAML document", 0), 0u);
  EXPECT_EQ(load_error("a: 1\n\n\n--- b\n").rfind("f.yaml:4: a second YAML document", 0), 0u);
  // An empty second document, and one after the end marker, count too.
  EXPECT_EQ(load_error("a: 1\n---\n").rfind("f.yaml:2: a second YAML document", 0), 0u);
  EXPECT_EQ(load_error("a: 1\n...\ngarbage\n").rfind("f.yaml:3: a second YAML document", 0), 0u);
}

// yaml-cpp reads a lone ',' as an empty document and never moves past it.
TEST(YamlReaderTest, ContentTheParserCannotReadIsRefused) {
  EXPECT_EQ(load_error(","), "f.yaml:1: not valid YAML: the parser cannot read past this point (a stray ',' or the like)");
  EXPECT_EQ(load_error(",[oal").rfind("f.yaml:1: not valid YAML", 0), 0u);
}

TEST(YamlReaderTest, ASyntaxErrorInALaterDocumentIsNamedToo) {
  EXPECT_EQ(load_error("a: 1\n---\nb: [1, 2\n").rfind("f.yaml:", 0), 0u);
  EXPECT_NE(load_error("a: 1\n---\nb: [1, 2\n").find("not valid YAML"), std::string::npos);
}

TEST(YamlReaderTest, AKeyGivenTwiceIsRefused) {
  const YamlReader reader("f.yaml");
  EXPECT_THROW(reader.expect_map(reader.load("a: 1\na: 2\n"), "", {"a"}), InputError);
}

}  // namespace
}  // namespace uavbench
