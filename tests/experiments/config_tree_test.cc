// The one config reader (experiments/config_tree.h) bounds what a document may cost: nesting,
// aliases by values and by bytes; memory stays linear in the input.
#include <gtest/gtest.h>

#include <string>

#include "experiments/config_tree.h"

namespace hipbot::experiments {
namespace {

std::string refusal_json(const std::string& text) {
  try {
    parse_json_document(text, "json");
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "accepted";
}

std::string refusal_yaml(const std::string& text, const ExpansionLimits& limits = {}) {
  try {
    parse_yaml_config(text, "config", limits);
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "accepted";
}

std::string nested(const std::string& open, const std::string& close, int depth) {
  std::string text;
  for (int k = 0; k < depth; ++k) text += open;
  for (int k = 0; k < depth; ++k) text += close;
  return text;
}

TEST(ConfigTree, JsonNestingIsBoundedAt256Levels) {
  EXPECT_EQ(refusal_json("{\"C\": " + nested("[", "]", 255) + "}"), "accepted");
  EXPECT_EQ(refusal_json("{\"C\": " + nested("[", "]", 256) + "}"),
            "json: nested deeper than 256 levels (under C)");
  // 20 000 levels (40 KB): refused at level 256, without building 20 000 paths (it took 782 MB).
  EXPECT_EQ(refusal_json("{\"C\": " + nested("[", "]", 20000) + "}"),
            "json: nested deeper than 256 levels (under C)");
  EXPECT_EQ(refusal_json(nested("[", "]", 300)), "json: nested deeper than 256 levels (under [0])");
}

TEST(ConfigTree, JsonDuplicateKeysAreNamedByTheirPath) {
  EXPECT_EQ(refusal_json("{\"options\": {\"tol\": 1, \"tol\": 2}}"), "options.tol: duplicate key");
  EXPECT_EQ(refusal_json("{\"rows\": [{}, {}, {\"x\": 1, \"x\": 2}]}"), "rows[2].x: duplicate key");
}

TEST(ConfigTree, YamlNestingIsBoundedAt256Levels) {
  EXPECT_EQ(refusal_yaml("a: " + nested("[", "]", 255) + "\n"), "accepted");
  EXPECT_NE(refusal_yaml("a: " + nested("[", "]", 300) + "\n").find(": nested deeper than 256 levels"),
            std::string::npos);
}

TEST(ConfigTree, TextMustBeUtf8AsNlohmannsWriterTakesIt) {
  // Each case against nlohmann's own check (its writer), which every config value meets later.
  const std::string cases[] = {"plain",
                               "caf\xc3\xa9",
                               "\xe2\x82\xac",
                               "\xf0\x9f\x98\x80",
                               "\xf4\x8f\xbf\xbf",  // valid
                               "\xae",
                               "\xc0\xaf",
                               "\xc3",
                               "\xe0\x80\xaf",
                               "\xed\xa0\x80",  // lone
                               "\xf4\x90\x80\x80",
                               "\xf8\x88\x80\x80\x80",
                               "ab\xe2\x82",
                               "\xef\xbf\xbf",
                               "\xf0\x8f\xbf\xbf"};
  for (const std::string& text : cases) {
    bool nlohmann_takes_it = true;
    try {
      (void)nlohmann::json(text).dump();
    } catch (const nlohmann::json::type_error&) {
      nlohmann_takes_it = false;
    }
    const std::string said = refusal_yaml("k: \"x" + text + "\"\n");
    SCOPED_TRACE(said);
    EXPECT_EQ(said == "accepted", nlohmann_takes_it);
    if (!nlohmann_takes_it) {
      EXPECT_EQ(said.rfind("k: not UTF-8 text (byte 0x", 0), 0u);
    }
  }
  EXPECT_EQ(refusal_yaml("k: 1.0 \xae\n"), "k: not UTF-8 text (byte 0xAE at offset 4)");
}

TEST(ConfigTree, SmallerExpansionLimitsRefuseEarlierWithTheSameMessages) {
  const std::string text =
      "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nb: [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n";
  EXPECT_EQ(refusal_yaml(text), "accepted");
  EXPECT_NE(
      refusal_yaml(text, ExpansionLimits{50, 1u << 20}).find("the document expands to more than 50 values"),
      std::string::npos);
  const std::string bytes = "a: &a \"" + std::string(600000, 'x') + "\"\nb: [*a, *a]\n";
  EXPECT_EQ(refusal_yaml(bytes), "accepted");
  EXPECT_NE(refusal_yaml(bytes, ExpansionLimits{1000, 64u << 10})
                .find("the document expands to more than 65536 bytes"),
            std::string::npos);
}

TEST(ConfigTree, YamlAliasesAreBoundedByBytesAsWellAsValues) {
  // 30 KB aliased 50 x 50 times: 2 600 values, 75 MB.
  const std::string big(30000, 'x');
  std::string text = "a: &a \"" + big + "\"\nb: &b [*a";
  for (int k = 1; k < 50; ++k) text += ", *a";
  text += "]\nc: [*b";
  for (int k = 1; k < 50; ++k) text += ", *b";
  text += "]\n";
  EXPECT_NE(refusal_yaml(text).find("the document expands to more than 64 MiB (through YAML aliases?)"),
            std::string::npos)
      << refusal_yaml(text);
  // Many small values: the count bound.
  std::string many = "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nb: &b [*a";
  for (int k = 1; k < 1000; ++k) many += ", *a";
  many += "]\nc: [*b";
  for (int k = 1; k < 200; ++k) many += ", *b";
  many += "]\n";
  EXPECT_NE(refusal_yaml(many).find("more than 1000000 values"), std::string::npos) << refusal_yaml(many);
}

}  // namespace
}  // namespace hipbot::experiments
