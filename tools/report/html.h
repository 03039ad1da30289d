// pitch::report HTML escaping: the one rule for every page pitch writes (the report, the
// replays, the overlays of `pitch check` and `pitch diff`). Text and attribute values are
// escaped for their context; data embedded in a <script> element is JSON in which no '<', '>'
// or '&' appears as such, so that it can neither close its element ("</script>") nor open a
// comment ("<!--") that would swallow the rest of the page.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pitch::report {

/// `text` for an element's content: & < > " ' as character references, every other byte as
/// is (pitch's pages are UTF-8), a NUL as U+FFFD.
std::string html_text(std::string_view text);

/// `value` for an attribute value written between double quotes (`name="..."`): the same
/// references as html_text, so that a quote can never end the value.
std::string html_attribute(std::string_view value);

/// `j` as JSON for a <script type="application/json"> element (read back with JSON.parse of
/// its textContent): compact, with every '<', '>', '&' (and U+2028, U+2029) written as a
/// \uXXXX escape, so that the element's text never holds "</script", "<!--" or "-->".
std::string json_for_script(const nlohmann::json& j);

}  // namespace pitch::report
