#include "view/view_page.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>

namespace foresight {
namespace {

/// The JSON a page's data element holds: base64, then zlib's inflate (as the page does it).
nlohmann::json decoded_page_data(const std::string& text) {
  using namespace boost::archive::iterators;
  using Decoder = transform_width<binary_from_base64<std::string::const_iterator>, 8, 6>;
  std::string unpadded = text;
  const std::size_t padding = unpadded.size() - unpadded.find_last_not_of('=') - 1;
  unpadded.erase(unpadded.size() - padding);
  std::string bytes(Decoder(unpadded.begin()), Decoder(unpadded.end()));
  uLongf size = 1 << 22;
  std::string json(size, '\0');
  EXPECT_EQ(
      uncompress(reinterpret_cast<Bytef*>(json.data()), &size,
                 reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size())),
      Z_OK);
  json.resize(size);
  return nlohmann::json::parse(json);
}

std::string data_element(const std::string& page) {
  const std::string open = R"(<script type="application/x-foresight-deflate" id="foresight-data">)";
  const std::size_t begin = page.find(open) + open.size();
  return page.substr(begin, page.find("</script>", begin) - begin);
}

TEST(ViewPage, InlinesEverythingAndFillsTheMarkers) {
  const nlohmann::json data = {{"runs", nlohmann::json::array()}, {"note", "a </script> <!-- b"}};
  const std::string page = view_page_html(data, "MADER & POF+MADER <seed 1> @FORESIGHT_DATA@");
  EXPECT_EQ(page.find("@FORESIGHT_"), std::string::npos);
  EXPECT_NE(
      page.find("<title>MADER &amp; POF+MADER &lt;seed 1&gt; &#64;FORESIGHT_DATA&#64;</title>"),
      std::string::npos);
  // The data, compressed: no string in it can end its element or hold a marker.
  const std::string element = data_element(page);
  EXPECT_EQ(element.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                      "0123456789+/="),
            std::string::npos);
  EXPECT_EQ(decoded_page_data(element), data);
  EXPECT_EQ(element, page_data_text(data));
  // three.js r111 and its OrbitControls from libjs-three, and the page's own script, inline:
  // nothing is loaded from elsewhere.
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("window.foresightView"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(ViewPage, TheSameDataGivesTheSamePage) {
  nlohmann::json data = {{"numbers", nlohmann::json::array()}};
  for (int i = 0; i < 5000; ++i) data["numbers"].push_back(0.001 * i);
  EXPECT_EQ(view_page_html(data, "t"), view_page_html(data, "t"));
  EXPECT_LT(page_data_text(data).size(), data.dump().size() / 2);  // it does compress
}

TEST(ViewPage, InvalidUtf8InTheDataIsReplacedNotFatal) {
  const nlohmann::json data = {{"reason", std::string("bad \xff byte")}};
  EXPECT_EQ(decoded_page_data(page_data_text(data))["reason"], "bad \xEF\xBF\xBD byte");
}

}  // namespace
}  // namespace foresight
