// The one escaping rule of pitch's pages (tools/report/html.h): text and attribute values cannot
// end their context, and embedded JSON cannot close its <script> element or open a comment, yet
// reads back as the same data.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tools/report/html.h"

namespace pitch::report {
namespace {

const std::string kHostile =
    "a\" onload=\"document.title=1337\" x='y' <!--<script>alert(1)</script>--> & </b>";

TEST(Html, TextAndAttributesHoldNoMarkupCharacter) {
  for (const std::string& e : {html_text(kHostile), html_attribute(kHostile)}) {
    EXPECT_EQ(e.find_first_of("<>\"'"), std::string::npos) << e;
    // Every '&' starts one of the references written.
    for (std::size_t at = e.find('&'); at != std::string::npos; at = e.find('&', at + 1)) {
      const std::string rest = e.substr(at, 6);
      EXPECT_TRUE(rest.rfind("&amp;", 0) == 0 || rest.rfind("&lt;", 0) == 0 ||
                  rest.rfind("&gt;", 0) == 0 || rest.rfind("&quot;", 0) == 0 ||
                  rest.rfind("&#39;", 0) == 0)
          << rest;
    }
  }
  EXPECT_EQ(html_attribute("a\"b"), "a&quot;b");
  EXPECT_EQ(html_text("x<y & 'z'"), "x&lt;y &amp; &#39;z&#39;");
  EXPECT_EQ(html_text("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 kept as is
  EXPECT_EQ(html_text(std::string("a\0b", 3)),
            "a\xef\xbf\xbd"
            "b");
}

TEST(Html, JsonForScriptCannotCloseItsElementAndReadsBack) {
  const nlohmann::json j = {{"title", kHostile},
                            {"caption", "<!-- x --> </SCRIPT> <script"},
                            {"ls",
                             "a\xe2\x80\xa8"
                             "b\xe2\x80\xa9"},
                            {"n", 1.5}};
  const std::string text = json_for_script(j);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(text.find('>'), std::string::npos) << text;
  EXPECT_EQ(text.find('&'), std::string::npos) << text;
  EXPECT_EQ(text.find("\xe2\x80\xa8"), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), j);
  // Invalid UTF-8 still gives a page (U+FFFD), not an exception.
  EXPECT_NO_THROW((void)json_for_script({{"t", std::string("\xff\xfe")}}));
}

}  // namespace
}  // namespace pitch::report
