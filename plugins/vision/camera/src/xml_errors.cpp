#include "xml_errors.hpp"

#include <tinyxml2.h>

namespace agarre::vision {

std::string describe_xml_error(const tinyxml2::XMLDocument& doc) {
  using namespace tinyxml2;
  switch (doc.ErrorID()) {
    case XML_ERROR_MISMATCHED_ELEMENT:
      return "an element is not closed, or is closed by another element's end tag";
    case XML_ERROR_PARSING_ATTRIBUTE:
      return "bad attribute: write each attribute once, as name=\"value\"";
    case XML_ERROR_PARSING_ELEMENT:
      return "cannot read an element";
    case XML_ERROR_PARSING_TEXT:
      return "cannot read the text of an element";
    case XML_ERROR_PARSING_COMMENT:
      return "a comment is not closed";
    case XML_ERROR_PARSING_DECLARATION:
      return "bad <?...?> declaration";
    case XML_ERROR_PARSING_CDATA:
      return "a CDATA section is not closed";
    case XML_ERROR_PARSING_UNKNOWN:
      return "a <!...> construct is not closed";
    case XML_ERROR_EMPTY_DOCUMENT:
      return "no element in the document";
    case XML_ERROR_PARSING:
      return "an element is not closed, or a '<' is out of place";
    default:
      return std::string("cannot read the markup (") + doc.ErrorName() + ")";
  }
}

}  // namespace agarre::vision
