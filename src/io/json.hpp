#pragma once
// The JSON periship writes (summary.json) and reads back (the sweep's table): nlohmann's
// ordered_json, whose objects keep insertion order so the files read in the order they were
// built and diff cleanly. A double dumps as the shortest text that reads back as the same
// double; NaN and infinities dump as null (JSON has no such numbers).
//
// ordered_json keeps an object's members in a vector: a reference from j["a"] is invalid once
// j gets another key, so fill a member through its reference before adding the next one.

#include <nlohmann/json.hpp>

#include <string>

namespace periship::io {

using Json = nlohmann::ordered_json;

// The text of a JSON file: two spaces per level, a final newline. Bytes that are not UTF-8
// (a case name or path in Latin-1) become U+FFFD instead of making dump() throw at a run's end.
inline std::string json_file_text(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

}  // namespace periship::io
