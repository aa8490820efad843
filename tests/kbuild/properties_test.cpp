// Tests of the Java .properties reader and of the Sweet Home 3D catalog keys on top of it:
// syntax (escapes, Latin-1, continuation, separators), unit conversion, fallbacks, and the
// issues malformed lines and incomplete entries produce.
#include "kbuild/properties.h"

#include <gtest/gtest.h>

namespace kbuild {
namespace {

const char* kOneBed =
    "license=Catalog licence\n"
    "id=Test#Catalog\n"
    "\n"
    "id#1=Test#bed1\n"
    "name#1=Bed\n"
    "category#1=Bedroom\n"
    "tags#1=Double, Wood ,,\n"
    "model#1=/test/bed1/bed1.obj\n"
    "width#1=170.5\n"
    "depth#1=216.5\n"
    "height#1=110.8\n"
    "elevation#1=42\n"
    "dropOnTopElevation#1=55\n"
    "movable#1=false\n"
    "doorOrWindow#1=TRUE\n"
    "creator#1=Scopia\n";

const ImportIssue* findIssue(const ImportIssues& issues, const std::string& fragment) {
  for (const ImportIssue& issue : issues) {
    if (issue.message.find(fragment) != std::string::npos) return &issue;
  }
  return nullptr;
}

TEST(CatalogProperties, ReadsEntryFieldsAndConvertsCentimetresToMetres) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(kOneBed, "test.properties", issues);
  ASSERT_TRUE(entries.ok()) << entries.error().message;
  EXPECT_TRUE(issues.empty());
  ASSERT_EQ(entries->size(), 1u);
  const CatalogEntry& bed = (*entries)[0];
  EXPECT_EQ(bed.id, "Test#bed1");
  EXPECT_EQ(bed.name, "Bed");
  EXPECT_EQ(bed.category, "Bedroom");
  EXPECT_EQ(bed.tags, (std::vector<std::string>{"Double", "Wood"}));
  EXPECT_EQ(bed.model_entry, "/test/bed1/bed1.obj");
  EXPECT_DOUBLE_EQ(bed.width_m, 1.705);
  EXPECT_DOUBLE_EQ(bed.depth_m, 2.165);
  EXPECT_DOUBLE_EQ(bed.height_m, 1.108);
  EXPECT_DOUBLE_EQ(bed.elevation_m, 0.42);
  EXPECT_DOUBLE_EQ(bed.drop_on_top_m, 0.55);
  EXPECT_FALSE(bed.movable);
  EXPECT_TRUE(bed.door_or_window);
  EXPECT_EQ(bed.creator, "Scopia");
  EXPECT_EQ(bed.license, "Catalog licence");
  EXPECT_EQ(bed.source, kb::ModelSource::Sh3fCatalog);
  EXPECT_EQ(bed.source_path, "test.properties");
  EXPECT_EQ(bed.line, 4);
  EXPECT_FALSE(bed.model_rotation.has_value());
  EXPECT_LT(bed.drop_on_top_m, 1.0);
}

TEST(CatalogProperties, ReturnsEntriesInNumberOrderWithDefaults) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#10=Ten\nmodel#10=t.obj\nwidth#10=1\ndepth#10=1\nheight#10=1\nlicense#10=Own\n"
      "name#2=Two\nmodel#2=w.obj\nwidth#2=1\ndepth#2=1\nheight#2=1\n",
      "cat.properties", issues);
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].name, "Two");
  EXPECT_EQ((*entries)[0].id, "cat.properties#2");  // No id#2 and no catalog id.
  EXPECT_EQ((*entries)[0].line, 7);
  EXPECT_DOUBLE_EQ((*entries)[0].drop_on_top_m, -1);
  EXPECT_TRUE((*entries)[0].movable);
  EXPECT_EQ((*entries)[1].name, "Ten");
  EXPECT_EQ((*entries)[1].license, "Own");
}

TEST(CatalogProperties, ReportsLineOfMalformedNumberAndSkipsTheEntry) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nmodel#1=a.obj\nwidth#1=12,5\ndepth#1=1\nheight#1=1\n", "f.properties", issues);
  ASSERT_TRUE(entries.ok());
  EXPECT_TRUE(entries->empty());
  const ImportIssue* bad = findIssue(issues, "not a number");
  ASSERT_NE(bad, nullptr);
  EXPECT_EQ(bad->file, "f.properties");
  EXPECT_EQ(bad->line, 3);
  EXPECT_NE(bad->message.find("width#1"), std::string::npos);
  EXPECT_NE(bad->message.find("12,5"), std::string::npos);
  const ImportIssue* skipped = findIssue(issues, "entry left out");
  ASSERT_NE(skipped, nullptr);
  EXPECT_TRUE(skipped->skipped);
  EXPECT_EQ(skipped->line, 1);
}

TEST(CatalogProperties, RejectsSizesThatAreNotPositive) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nmodel#1=a.obj\nwidth#1=0\ndepth#1=1\nheight#1=-3\n", "f", issues);
  ASSERT_TRUE(entries.ok());
  EXPECT_TRUE(entries->empty());
  EXPECT_NE(findIssue(issues, "width#1: 0 must be greater than 0"), nullptr);
  EXPECT_NE(findIssue(issues, "height#1: -3 must be greater than 0"), nullptr);
}

TEST(CatalogProperties, SkipsEntryMissingRequiredKeysNamingThem) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nwidth#1=1\ndepth#1=1\n\nname#2=B\nmodel#2=b.obj\nwidth#2=1\ndepth#2=1\nheight#2="
      "1\n",
      "f", issues);
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ((*entries)[0].name, "B");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_EQ(issues[0].line, 1);
  EXPECT_NE(issues[0].message.find("model#1, height#1"), std::string::npos) << issues[0].message;
}

TEST(CatalogProperties, ParsesModelRotation) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nmodel#1=a.obj\nwidth#1=1\ndepth#1=1\nheight#1=1\n"
      "modelRotation#1=1 0 0 0 0 1 0 -1 0\n",
      "f", issues);
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 1u);
  ASSERT_TRUE((*entries)[0].model_rotation.has_value());
  const std::array<double, 9> expected{1, 0, 0, 0, 0, 1, 0, -1, 0};
  EXPECT_EQ(*(*entries)[0].model_rotation, expected);
  EXPECT_TRUE(issues.empty());
}

TEST(CatalogProperties, ReportsBadModelRotationAndSkipsTheEntry) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nmodel#1=a.obj\nwidth#1=1\ndepth#1=1\nheight#1=1\nmodelRotation#1=1 0 0 0 1 0 0 0\n"
      "name#2=B\nmodel#2=b.obj\nwidth#2=1\ndepth#2=1\nheight#2=1\nmodelRotation#2=0 0 0 0 0 0 0 0 "
      "0\n",
      "f", issues);
  ASSERT_TRUE(entries.ok());
  EXPECT_TRUE(entries->empty());
  const ImportIssue* count = findIssue(issues, "expected 9 numbers");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->line, 6);
  const ImportIssue* singular = findIssue(issues, "singular");
  ASSERT_NE(singular, nullptr);
  EXPECT_EQ(singular->line, 12);
  int skipped = 0;
  for (const ImportIssue& issue : issues) skipped += issue.skipped;
  EXPECT_EQ(skipped, 2);
}

TEST(CatalogProperties, ReportsBooleanThatIsNotTrueOrFalse) {
  ImportIssues issues;
  auto entries = parseCatalogProperties(
      "name#1=A\nmodel#1=a.obj\nwidth#1=1\ndepth#1=1\nheight#1=1\nmovable#1=yes\n", "f", issues);
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_TRUE((*entries)[0].movable);
  const ImportIssue* issue = findIssue(issues, "not true or false");
  ASSERT_NE(issue, nullptr);
  EXPECT_EQ(issue->line, 6);
  EXPECT_FALSE(issue->skipped);
}

TEST(CatalogProperties, FailsOnFileWithoutNumberedEntries) {
  ImportIssues issues;
  auto entries = parseCatalogProperties("# nothing\nname=Catalog\n", "empty.properties", issues);
  ASSERT_FALSE(entries.ok());
  EXPECT_NE(entries.error().message.find("empty.properties"), std::string::npos);
}

TEST(JavaProperties, DecodesUnicodeEscapesAndLatin1ToUtf8) {
  ImportIssues issues;
  // "Bill 10\u20ac", a Latin-1 e-acute (0xE9), and a surrogate pair.
  const std::string bytes = "a=Bill 10\\u20ac\nb=caf\xE9\nc=\\uD83D\\uDE00\nd=tab\\there\\n\n";
  auto properties = parseJavaProperties(bytes, "f", issues);
  ASSERT_EQ(properties.size(), 4u);
  EXPECT_EQ(properties[0].value, "Bill 10\xE2\x82\xAC");
  EXPECT_EQ(properties[1].value, "caf\xC3\xA9");
  EXPECT_EQ(properties[2].value, "\xF0\x9F\x98\x80");
  EXPECT_EQ(properties[3].value, "tab\there\n");
  EXPECT_TRUE(issues.empty());
}

TEST(JavaProperties, JoinsContinuationLinesAndKeepsTheFirstLineNumber) {
  ImportIssues issues;
  auto properties = parseJavaProperties(
      "# comment\nkey = one, \\\n      two, \\\n  three\nescaped=ends in backslash\\\\\nnext=1\n",
      "f", issues);
  ASSERT_EQ(properties.size(), 3u);
  EXPECT_EQ(properties[0].key, "key");
  EXPECT_EQ(properties[0].value, "one, two, three");
  EXPECT_EQ(properties[0].line, 2);
  EXPECT_EQ(properties[1].value, "ends in backslash\\");
  EXPECT_EQ(properties[2].key, "next");
  EXPECT_EQ(properties[2].line, 6);
}

TEST(JavaProperties, AcceptsAllSeparatorsCommentsAndLineEndings) {
  ImportIssues issues;
  auto properties = parseJavaProperties(
      "! bang comment\r\n  # indented comment\r\na:colon\r\nb   spaced value\rc = \r\nd\\=e\\ "
      "f=g\n",
      "f", issues);
  ASSERT_EQ(properties.size(), 4u);
  EXPECT_EQ(properties[0].key, "a");
  EXPECT_EQ(properties[0].value, "colon");
  EXPECT_EQ(properties[0].line, 3);
  EXPECT_EQ(properties[1].key, "b");
  EXPECT_EQ(properties[1].value, "spaced value");
  EXPECT_EQ(properties[2].key, "c");
  EXPECT_EQ(properties[2].value, "");
  EXPECT_EQ(properties[2].line, 5);
  EXPECT_EQ(properties[3].key, "d=e f");
  EXPECT_EQ(properties[3].value, "g");
  EXPECT_TRUE(issues.empty());
}

TEST(JavaProperties, ReportsLineWithoutSeparator) {
  ImportIssues issues;
  auto properties = parseJavaProperties("a=1\njustakey\nb=2\n", "cat.properties", issues);
  ASSERT_EQ(properties.size(), 2u);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].file, "cat.properties");
  EXPECT_EQ(issues[0].line, 2);
  EXPECT_NE(issues[0].message.find("justakey"), std::string::npos);
  EXPECT_NE(issues[0].message.find("no '=' or ':'"), std::string::npos);
}

TEST(JavaProperties, ReportsMalformedUnicodeEscape) {
  ImportIssues issues;
  auto properties = parseJavaProperties("a=\\u12G4\nb=ok\n", "f", issues);
  ASSERT_EQ(properties.size(), 1u);
  EXPECT_EQ(properties[0].key, "b");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 1);
  EXPECT_NE(issues[0].message.find("\\uXXXX"), std::string::npos);
}

}  // namespace
}  // namespace kbuild
