// The replay page: one self-contained HTML file that opens from the file system, with no server
// and no network. Its scripts (three.js r111 from Debian's libjs-three, its OrbitControls, and the
// page's own viewer.js) and its style are inlined at build time; the runs' data (page_data.hpp) is
// a script element of type application/x-foresight-deflate holding the JSON compressed with zlib
// and written in base64, which the page inflates with the browser's own DecompressionStream. A
// 60 s run of 32 agents is 11 MB of JSON and 3 MB on the page: the browser parses a third of the
// text before the script runs (docs/viewer.md has the load times).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace foresight {

/// The page for `data` (page_data()), titled `title`.
std::string view_page_html(const nlohmann::json& data, const std::string& title);

/// The text of the page's data element for `data`: base64 of the zlib-compressed JSON (invalid
/// UTF-8 in strings replaced by U+FFFD).
std::string page_data_text(const nlohmann::json& data);

}  // namespace foresight
