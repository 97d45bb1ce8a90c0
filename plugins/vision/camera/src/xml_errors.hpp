// tinyxml2's parse errors in words: its own text ("Error=XML_ERROR_... ErrorID=n ...") does not say
// what is wrong.
#pragma once

#include <string>

namespace tinyxml2 {
class XMLDocument;
}

namespace agarre::vision {

std::string describe_xml_error(const tinyxml2::XMLDocument& doc);

}  // namespace agarre::vision
