#include "io/json_writer.hpp"

#include "io/io_test_support.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

using periship::io::Json;

namespace {

// Parses the text of a dumped number back the way any JSON reader would.
double parse_back(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "trailing text in '" << text << "'";
  return v;
}

}  // namespace

TEST(Json, EscapesQuotesBackslashAndControlCharacters) {
  const Json j(std::string("a\"b\\c/\n\r\t\b\f\x01\x1f\x7f") + "\xc3\xa9");
  EXPECT_EQ(j.dump(), R"("a\"b\\c/\n\r\t\b\f\u0001\u001f)" "\x7f\xc3\xa9\"");
  EXPECT_EQ(Json(std::string("nul\0x", 5)).dump(), R"("nul\u0000x")");
}

TEST(Json, DoublesRoundTripExactly) {
  for (const double v : {0.1, 1e-300, 1.0 / 3.0, -2.0 / 3.0, 6.02214076e23, DBL_MAX, DBL_MIN,
                         std::numeric_limits<double>::denorm_min(), 0.0, -0.0, 1.0, 123456789.0}) {
    const std::string text = Json(v).dump();
    const double back = parse_back(text);
    EXPECT_EQ(back, v) << text;
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << text;
  }
  EXPECT_EQ(Json(0.1).dump(), "0.10000000000000001");  // the "%.17g" text
  EXPECT_EQ(Json(1e-300).dump(), "1e-300");
  EXPECT_EQ(Json(1.0 / 3.0).dump(), "0.33333333333333331");
}

TEST(Json, NonFiniteNumbersAreNull) {
  EXPECT_EQ(Json(std::nan("")).dump(), "null");
  EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).dump(), "null");
  Json o = Json::object();
  o["peak"] = std::nan("");
  EXPECT_EQ(o.dump(-1), R"({"peak":null})");
}

TEST(Json, IntegersAreExact) {
  EXPECT_EQ(Json(std::numeric_limits<std::int64_t>::max()).dump(), "9223372036854775807");
  EXPECT_EQ(Json(std::numeric_limits<std::int64_t>::min()).dump(), "-9223372036854775808");
  EXPECT_EQ(Json(std::size_t{8036}).dump(), "8036");
  EXPECT_EQ(Json(-7).dump(), "-7");
  EXPECT_EQ(Json(4000000000u).dump(), "4000000000");
  EXPECT_EQ(Json(true).dump(), "true");
  EXPECT_EQ(Json(false).dump(), "false");
  EXPECT_EQ(Json().dump(), "null");
}

TEST(Json, ObjectKeepsInsertionOrderAndReassignsInPlace) {
  Json j = Json::object();
  j["zeta"] = 1;
  j["alpha"] = 2;
  j["mid"] = "three";
  j["alpha"] = 20;  // replaced where it stands, not moved or duplicated
  EXPECT_EQ(j.dump(-1), R"({"zeta":1,"alpha":20,"mid":"three"})");
}

TEST(Json, ReferencesStayValidWhenKeysAreAdded) {
  Json j;
  Json& first = j["first"];
  for (int i = 0; i < 100; ++i) j[std::string("k").append(std::to_string(i))] = i;
  first = "still here";
  EXPECT_EQ(j.dump(-1).substr(0, 22), R"({"first":"still here",)");
}

TEST(Json, NestedPrettyOutput) {
  Json j;
  j["points"] = std::size_t{3};
  j["force"]["x"] = 1.5;
  j["force"]["total"] = 2.5;
  j["list"].push_back(1);
  j["list"].push_back("a");
  j["empty_array"] = Json::array();
  j["empty_object"] = Json::object();
  EXPECT_EQ(j.dump(2),
            "{\n"
            "  \"points\": 3,\n"
            "  \"force\": {\n"
            "    \"x\": 1.5,\n"
            "    \"total\": 2.5\n"
            "  },\n"
            "  \"list\": [\n"
            "    1,\n"
            "    \"a\"\n"
            "  ],\n"
            "  \"empty_array\": [],\n"
            "  \"empty_object\": {}\n"
            "}");
  EXPECT_EQ(j.dump(-1),
            R"({"points":3,"force":{"x":1.5,"total":2.5},"list":[1,"a"],"empty_array":[],"empty_object":{}})");
}

TEST(Json, MisuseThrows) {
  Json a = Json::array();
  EXPECT_THROW(a["key"], std::logic_error);
  Json o = Json::object();
  EXPECT_THROW(o.push_back(1), std::logic_error);
  Json n(3.0);
  EXPECT_THROW(n["key"], std::logic_error);
}

TEST(WriteTextFileAtomically, WritesReplacesAndLeavesNoTemporary) {
  periship::io::test::ScratchDir dir;
  const auto path = dir / "summary.json";
  periship::io::write_text_file_atomically(path, "first\n");
  EXPECT_EQ(periship::io::test::read_text(path), "first\n");
  periship::io::write_text_file_atomically(path, "second");
  EXPECT_EQ(periship::io::test::read_text(path), "second");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
}

TEST(WriteTextFileAtomically, FailureNamesThePath) {
  periship::io::test::ScratchDir dir;
  const auto path = dir / "no_such_folder" / "summary.json";
  try {
    periship::io::write_text_file_atomically(path, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}
