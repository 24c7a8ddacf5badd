// What summary.json relies on of io::Json (nlohmann's ordered_json): doubles that read back to
// the bit, integers exact, NaN as null, keys in insertion order, the file's layout, and text
// that is not UTF-8 written rather than thrown on.
#include "io/json.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using periship::io::Json;

namespace {

// Parses the text of a dumped number back the way any other JSON reader would (strtod).
double strtod_back(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "trailing text in '" << text << "'";
  return v;
}

// v written and read back (by nlohmann and by strtod) is v to the bit, its sign included.
void expect_round_trip(double v) {
  const std::string text = Json(v).dump();
  const double by_strtod = strtod_back(text);
  const double by_parse = Json::parse(text).get<double>();
  EXPECT_EQ(by_strtod, v) << text;
  EXPECT_EQ(by_parse, v) << text;
  EXPECT_EQ(std::signbit(by_strtod), std::signbit(v)) << text;
  EXPECT_EQ(std::signbit(by_parse), std::signbit(v)) << text;
}

}  // namespace

TEST(Json, EscapesQuotesBackslashAndControlCharacters) {
  const Json j(std::string("a\"b\\c/\n\r\t\b\f\x01\x1f\x7f") + "\xc3\xa9");
  EXPECT_EQ(j.dump(), R"("a\"b\\c/\n\r\t\b\f\u0001\u001f)"
                      "\x7f\xc3\xa9\"");
  EXPECT_EQ(Json(std::string("nul\0x", 5)).dump(), R"("nul\u0000x")");
}

TEST(Json, DoublesRoundTripExactly) {
  for (const double v :
       {0.1, 1e-300, 1.0 / 3.0, -2.0 / 3.0, 6.02214076e23, DBL_MAX, DBL_MIN, std::numeric_limits<double>::denorm_min(), 0.0, -0.0,
        1.0, 123456789.0, 0.30000000000000004, 5e-324, 9007199254740993.0})
    expect_round_trip(v);
  // Random bit patterns over the whole range of finite doubles.
  std::mt19937_64 bits(12345);
  int finite = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    ++finite;
    expect_round_trip(v);
  }
  EXPECT_GT(finite, 19000);
  // The shortest text, not "%.17g": 0.1 is "0.1", not "0.10000000000000001".
  EXPECT_EQ(Json(0.1).dump(), "0.1");
  EXPECT_EQ(Json(1e-300).dump(), "1e-300");
  EXPECT_EQ(Json(1.0 / 3.0).dump(), "0.3333333333333333");
}

TEST(Json, NonFiniteNumbersAreNull) {
  EXPECT_EQ(Json(std::nan("")).dump(), "null");
  EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).dump(), "null");
  Json o = Json::object();
  o["peak"] = std::nan("");
  EXPECT_EQ(o.dump(), R"({"peak":null})");
}

TEST(Json, IntegersAreExact) {
  EXPECT_EQ(Json(std::numeric_limits<std::int64_t>::max()).dump(), "9223372036854775807");
  EXPECT_EQ(Json(std::numeric_limits<std::int64_t>::min()).dump(), "-9223372036854775808");
  EXPECT_EQ(Json(std::numeric_limits<std::size_t>::max()).dump(), "18446744073709551615");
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
  EXPECT_EQ(j.dump(), R"({"zeta":1,"alpha":20,"mid":"three"})");
  // Negative control: nlohmann::json (not ordered) sorts the keys.
  nlohmann::json sorted;
  sorted["zeta"] = 1;
  sorted["alpha"] = 2;
  EXPECT_EQ(sorted.dump(), R"({"alpha":2,"zeta":1})");
}

// The layout summary.json has always had: two spaces per level, "key": value, empty
// containers on one line, a final newline.
TEST(Json, FileTextLayout) {
  Json j;
  j["points"] = std::size_t{3};
  j["force"]["x"] = 1.5;
  j["force"]["total"] = 2.5;
  j["list"].push_back(1);
  j["list"].push_back("a");
  j["empty_array"] = Json::array();
  j["empty_object"] = Json::object();
  EXPECT_EQ(periship::io::json_file_text(j),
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
            "}\n");
  EXPECT_EQ(Json::parse(periship::io::json_file_text(j)), j);
}

TEST(Json, FileTextReplacesBytesThatAreNotUtf8) {
  Json j;
  j["case"] = std::string("glace \xe9paisse");               // Latin-1 e-acute
  EXPECT_THROW((void)j.dump(), nlohmann::json::type_error);  // what json_file_text avoids
  EXPECT_EQ(periship::io::json_file_text(j), "{\n  \"case\": \"glace \xef\xbf\xbdpaisse\"\n}\n");
}
