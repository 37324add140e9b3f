#include "view/view_page.hpp"

#include <zlib.h>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <stdexcept>

#include "view/view_template.hpp"

namespace foresight {
namespace {

constexpr std::string_view kTitleMarker = "@FORESIGHT_TITLE@";
constexpr std::string_view kDataMarker = "@FORESIGHT_DATA@";

std::string html_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '@':  // so that the title cannot hold a marker
        out += "&#64;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

/// `bytes` in zlib's format (RFC 1950), which the browser's DecompressionStream('deflate') reads.
std::string deflated(const std::string& bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  const int status = compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                               reinterpret_cast<const Bytef*>(bytes.data()),
                               static_cast<uLong>(bytes.size()), Z_BEST_COMPRESSION);
  if (status != Z_OK)
    throw std::runtime_error("zlib could not compress the page's data (status " +
                             std::to_string(status) + ")");
  out.resize(size);
  return out;
}

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

void replace_once(std::string& page, std::string_view marker, const std::string& value) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos || page.find(marker, at + marker.size()) != std::string::npos)
    throw std::logic_error("the viewer template must hold " + std::string(marker) + " once");
  page.replace(at, marker.size(), value);
}

}  // namespace

std::string page_data_text(const nlohmann::json& data) {
  return base64(deflated(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
}

std::string view_page_html(const nlohmann::json& data, const std::string& title) {
  std::string page;
  for (std::size_t i = 0; i < detail::kViewTemplateChunkCount; ++i)
    page += detail::kViewTemplateChunks[i];
  // The data last, and base64 (no '@', no '<': it cannot hold a marker or end its element).
  replace_once(page, kTitleMarker, html_escaped(title));
  replace_once(page, kDataMarker, page_data_text(data));
  return page;
}

}  // namespace foresight
