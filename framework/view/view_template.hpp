// The replay page's template, generated at build time by embed_page.cmake: viewer.html with its
// style and scripts inlined, in chunks (their concatenation is the page). It holds the markers
// @FORESIGHT_TITLE@ and @FORESIGHT_DATA@, which view_page.cpp fills in.
#pragma once

#include <cstddef>

namespace foresight::detail {

extern const char* const kViewTemplateChunks[];
extern const std::size_t kViewTemplateChunkCount;

}  // namespace foresight::detail
