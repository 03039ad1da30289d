// The YAML tree: marks, duplicate keys, merging, path setting, strict scalars, suggestions.
#include <gtest/gtest.h>

#include "worlds/map_reader.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {
namespace {

TEST(YamlTree, MarksAreOneBased) {
  const Value v = parse_yaml("a: 1\nb:\n  c: [1, 2]\n", "t.yaml");
  ASSERT_TRUE(v.is_map());
  EXPECT_EQ(v.key_marks[1].line, 2);
  EXPECT_EQ(v.key_marks[1].column, 1);
  const Value* c = v.find("b")->find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->mark.line, 3);
  EXPECT_EQ(c->mark.column, 6);
  EXPECT_EQ(c->seq[1].mark.column, 10);
}

TEST(YamlTree, DuplicateKeyIsRefusedWithBothLines) {
  try {
    parse_yaml("a: 1\nb: 2\na: 3\n", "t.yaml");
    FAIL() << "duplicate accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3:1: a: duplicate key (first defined at line 1)");
  }
}

TEST(YamlTree, SyntaxErrorHasLineAndColumn) {
  try {
    parse_yaml("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.mark().file, "bad.yaml");
    EXPECT_GT(e.mark().line, 0);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
  }
}

TEST(YamlTree, MergeReplacesScalarsAndMergesMaps) {
  Value base = parse_yaml("a: {x: 1, y: 2}\nb: [1, 2]\n", "base");
  merge_into(base, parse_yaml("a: {y: 5, z: 6}\nb: [3]\n", "over"));
  EXPECT_EQ(emit_yaml(base), "a:\n  x: 1\n  y: 5\n  z: 6\nb: [3]\n");
}

TEST(YamlTree, SetPathCreatesMapsAndIndexesLists) {
  Value root = parse_yaml("a: {list: [1, 2, 3]}\n", "t");
  set_path(root, "a.list.1", parse_yaml("9", "--set"), {"--set", 1, 1});
  set_path(root, "b.c", parse_yaml("x", "--set"), {"--set", 2, 1});
  EXPECT_EQ(emit_yaml(root), "a:\n  list: [1, 9, 3]\nb:\n  c: x\n");
  EXPECT_THROW(set_path(root, "a.list.7", Value{}, {"--set", 3, 1}), ConfigError);
}

TEST(MapReader, NumbersAreParsedWholly) {
  const Value v = parse_yaml("a: 1.5\nb: 1.5x\nc: '2'\nd: .nan\ne: 1e3\n", "t");
  MapReader r(v);
  EXPECT_DOUBLE_EQ(r.number("a", 0), 1.5);
  EXPECT_THROW(r.number("b", 0), ConfigError);
  EXPECT_THROW(r.number("c", 0), ConfigError);
  EXPECT_THROW(r.number("d", 0), ConfigError);
  EXPECT_DOUBLE_EQ(r.number("e", 0), 1000.0);
  EXPECT_DOUBLE_EQ(r.number("absent", 7.0), 7.0);
}

TEST(MapReader, IntegersRefuseFractions) {
  const Value v = parse_yaml("n: 0.5\nm: 12\n", "t");
  MapReader r(v);
  EXPECT_THROW(r.integer("n", 0, 0, 100), ConfigError);
  EXPECT_EQ(r.integer("m", 0, 0, 100), 12);
  EXPECT_THROW(r.integer("m", 0, 0, 10), ConfigError);
}

TEST(MapReader, UnknownKeySuggestsTheClosest) {
  const Value v = parse_yaml("lenght: 4\n", "t.yaml");
  MapReader r(&v, "field", v.mark);
  r.number("length", 4.0);
  r.number("width", 2.8);
  try {
    r.finish();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:1:1: field.lenght: unknown key (did you mean 'length'?)");
  }
}

TEST(MapReader, ClosestMatchIgnoresFarWords) {
  EXPECT_EQ(closest_match("alpah", {"alpha", "gamma"}), "alpha");
  EXPECT_EQ(closest_match("zzzzzz", {"alpha", "gamma"}), "");
}

TEST(Range, Describes) {
  EXPECT_EQ((Range{0, 1, true, false}).describe(), "(0, 1]");
  EXPECT_TRUE(kPositive.contains(1e-9));
  EXPECT_FALSE(kPositive.contains(0.0));
}

}  // namespace
}  // namespace pitch::worlds
