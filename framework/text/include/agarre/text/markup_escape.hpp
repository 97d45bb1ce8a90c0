// Text put inside XML or HTML markup: in element text and in double-quoted attribute values.
#pragma once

#include <string>
#include <string_view>

namespace agarre::text {

// `text` with &, <, > and " written as entities (&amp; &lt; &gt; &quot;), so that it reads back
// as the same characters in XML and in HTML; everything else, UTF-8 included, is kept as is.
std::string escape_markup(std::string_view text);

}  // namespace agarre::text
