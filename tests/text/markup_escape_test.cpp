// escape_markup: the four characters XML and HTML give a meaning to, and nothing else.
#include <catch2/catch.hpp>

#include "agarre/text/markup_escape.hpp"

using agarre::text::escape_markup;

TEST_CASE("the characters with a meaning in markup become entities") {
  CHECK(escape_markup("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  CHECK(escape_markup("&amp;") == "&amp;amp;");  // already escaped text is escaped again: it is text
}

TEST_CASE("other text is kept as it is") {
  CHECK(escape_markup("").empty());
  CHECK(escape_markup("grasp.search 'left' — 10 mm") == "grasp.search 'left' — 10 mm");
  CHECK(escape_markup(std::string_view("a\0b", 3)) == std::string("a\0b", 3));
}
