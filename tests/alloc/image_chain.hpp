// Task XML for the allocation tests: image chains of demo plugins, each a 640x480
// demo.image_source followed by filters alternating demo.invert and demo.scale.
#pragma once

#include <string>

namespace agarre::alloc {

// `chains` independent chains ("left", "right", ...), each `filters` long, run with `threads`.
inline std::string image_chains_xml(int chains, int filters, unsigned threads) {
  static const char* const cameras[] = {"left", "right", "third", "fourth"};
  std::string x = "<task name=\"image_chains\">\n  <clock mode=\"free\" period=\"0.04\"/>\n  <executor threads=\"" +
                  std::to_string(threads) + "\"/>\n";
  for (int c = 0; c < chains; ++c) {
    const std::string cam = cameras[c % 4];
    x += "  <component id=\"" + cam + "_camera\" type=\"demo.image_source\"><param name=\"camera\" value=\"" + cam +
         "\"/></component>\n";
    std::string previous = cam + "_camera";
    for (int f = 0; f < filters; ++f) {
      const std::string id = cam + "_f" + std::to_string(f);
      if (f % 2 == 0) {
        x += "  <component id=\"" + id + "\" type=\"demo.invert\"/>\n";
      } else {
        x += "  <component id=\"" + id + "\" type=\"demo.scale\"><param name=\"gain\" value=\"0.9\"/>"
             "<param name=\"offset\" value=\"10\"/></component>\n";
      }
      x += "  <connect from=\"" + previous + ".image\" to=\"" + id + ".image\"/>\n";
      previous = id;
    }
  }
  return x + "</task>\n";
}

}  // namespace agarre::alloc
