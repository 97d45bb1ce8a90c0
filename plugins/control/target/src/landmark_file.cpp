#include "agarre/control/landmark_file.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace agarre::control {

namespace {

std::string located(const std::string& source, int line, const std::string& message) {
  return source + ":" + std::to_string(line) + ": " + message;
}

// Shortest decimal that reads back as the same double.
std::string shortest(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  void error(const tinyxml2::XMLElement* at, const std::string& message) {
    errors.push_back(located(source_, at ? at->GetLineNum() : 0, message));
  }

  double number(const tinyxml2::XMLElement* e, const char* name) {
    const char* text = e->Attribute(name);
    const char* camera = e->Attribute("name");
    const std::string where =
        std::string("<") + e->Name() + (camera ? std::string(" name=\"") + camera + "\"" : std::string()) + ">";
    if (!text) {
      error(e, where + " has no " + name + " attribute");
      return 0.0;
    }
    double value = 0.0;
    const std::string_view s(text);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
      error(e, where + " " + name + "=\"" + text + "\" is not a finite number");
      return 0.0;
    }
    return value;
  }

  std::vector<std::string> errors;

 private:
  const std::string& source_;
};

}  // namespace

LandmarkRead parse_landmark(const std::string& text, const std::string& source_name) {
  LandmarkRead out;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    out.errors.push_back(located(source_name, doc.ErrorLineNum(), std::string("not a readable XML document (") +
                                                                      doc.ErrorName() + ")"));
    return out;
  }
  Reader reader(source_name);
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "landmark") {
    reader.error(root, std::string("the root element is <") + (root ? root->Name() : "") + ">, expected <landmark>");
    out.errors = reader.errors;
    return out;
  }
  LandmarkImage landmark;
  if (const char* version = root->Attribute("version"); !version || std::string_view(version) != "1") {
    reader.error(root, std::string("<landmark> version is \"") + (version ? version : "") + "\", expected \"1\"");
  }
  const char* border = root->Attribute("finger_border");
  if (!border) {
    reader.error(root, "<landmark> has no finger_border attribute (top, bottom, left or right)");
  } else if (const auto b = parse_image_border(border)) {
    landmark.finger_border = *b;
  } else {
    reader.error(root, std::string("<landmark> finger_border=\"") + border + "\" is not top, bottom, left or right");
  }
  bool seen[2] = {false, false};
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "camera") {
      reader.error(e, std::string("unknown element <") + e->Name() + "> in <landmark>, expected <camera>");
      continue;
    }
    const char* name = e->Attribute("name");
    const std::string_view n = name ? name : "";
    if (n != "left" && n != "right") {
      reader.error(e, "<camera> name=\"" + std::string(n) + "\" is not left or right");
      continue;
    }
    const int index = n == "left" ? 0 : 1;
    if (seen[index]) {
      reader.error(e, "a second <camera name=\"" + std::string(n) + "\">");
      continue;
    }
    seen[index] = true;
    std::array<vision::Pixel, 2>& pixels = index == 0 ? landmark.left : landmark.right;
    pixels[0] = {reader.number(e, "p1_u_px"), reader.number(e, "p1_v_px")};
    pixels[1] = {reader.number(e, "p2_u_px"), reader.number(e, "p2_v_px")};
  }
  for (int i = 0; i < 2; ++i) {
    if (!seen[i]) reader.error(root, std::string("<landmark> has no <camera name=\"") + (i == 0 ? "left" : "right") + "\">");
  }
  out.errors = std::move(reader.errors);
  if (out.errors.empty()) out.landmark = landmark;
  return out;
}

LandmarkRead read_landmark_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    LandmarkRead out;
    out.errors.push_back(file.string() + ": cannot open the landmark file");
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_landmark(text.str(), file.string());
}

std::string format_landmark(const LandmarkImage& landmark) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- The landmark segment in both images (docs/control.md, thesis §6.4.1). -->\n"
      << "<landmark version=\"1\" finger_border=\"" << to_string(landmark.finger_border) << "\">\n";
  for (int i = 0; i < 2; ++i) {
    const std::array<vision::Pixel, 2>& p = i == 0 ? landmark.left : landmark.right;
    out << "  <camera name=\"" << (i == 0 ? "left" : "right") << "\" p1_u_px=\"" << shortest(p[0].u_px)
        << "\" p1_v_px=\"" << shortest(p[0].v_px) << "\" p2_u_px=\"" << shortest(p[1].u_px) << "\" p2_v_px=\""
        << shortest(p[1].v_px) << "\"/>\n";
  }
  out << "</landmark>\n";
  return out.str();
}

bool write_landmark_file(const LandmarkImage& landmark, const std::filesystem::path& file, std::string* error) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (out) out << format_landmark(landmark);
  if (!out) {
    if (error) *error = file.string() + ": cannot write the landmark file";
    return false;
  }
  return true;
}

}  // namespace agarre::control
