#include "agarre/sim/object_file.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "agarre/sim/silhouette.hpp"
#include "number_list.hpp"

namespace agarre::sim {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

// Allowed range of a numeric attribute, with its default when it is optional.
struct NumberRule {
  const char* name;
  double min;
  double max;
  std::optional<double> fallback;  // nothing: required
};

constexpr double kMaxCoordinateM = 10.0;

std::string range_text(const NumberRule& rule) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "[%g, %g]", rule.min, rule.max);
  return buffer;
}

class ObjectFileReader {
 public:
  explicit ObjectFileReader(const std::filesystem::path& file) : file_(file) {}

  ObjectLoad read() {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file_.string().c_str()) != tinyxml2::XML_SUCCESS) {
      if (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND || doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
        error(0, "cannot open the object file");
      else
        error(doc.ErrorLineNum(), std::string("not well-formed XML (") + doc.ErrorName() + ")");
      return finish();
    }
    const XMLElement* root = doc.RootElement();
    if (!root) {  // only comments or text: well-formed for tinyxml2 (found by fuzzing)
      error(1, "the file has no element, expected <object>");
      return finish();
    }
    if (std::string(root->Name()) != "object") {
      error(root->GetLineNum(), "the root element is <" + std::string(root->Name()) + ">, expected <object>");
      return finish();
    }
    check_attributes(root, {"name", "description", "thickness_m", "density_kg_m3", "friction", "collision_tolerance_m",
                            "max_collision_tolerance_m", "max_collision_pieces"});
    ObjectParameters parameters;
    const char* name = root->Attribute("name");
    if (name == nullptr || *name == '\0') {
      error(root->GetLineNum(), "<object> needs a name=\"...\" attribute");
    } else if (!valid_name(name)) {
      error(root->GetLineNum(), "name \"" + std::string(name) + "\" may only use letters, digits, '_' and '-'");
    } else {
      parameters.name = name;
    }
    if (const char* description = root->Attribute("description")) parameters.description = description;
    parameters.thickness_m = number(root, {"thickness_m", 0.0005, 0.5, std::nullopt});
    parameters.density_kg_m3 = number(root, {"density_kg_m3", 10.0, 25000.0, std::nullopt});
    parameters.friction = number(root, {"friction", 0.0, 2.0, 0.6});
    // The collision pieces (docs/sim.md, "Collision pieces"): the tolerance may not exceed the
    // maximum it is raised to.
    const CollisionOptions defaults;
    parameters.collision.max_tolerance_m = number(root, {"max_collision_tolerance_m", 0.0, 0.02, defaults.max_tolerance_m});
    parameters.collision.tolerance_m = number(
        root, {"collision_tolerance_m", 0.0, 0.02, std::min(defaults.tolerance_m, parameters.collision.max_tolerance_m)});
    if (parameters.collision.tolerance_m > parameters.collision.max_tolerance_m) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "collision_tolerance_m=\"%g\" exceeds max_collision_tolerance_m=\"%g\"; give a larger maximum",
                    parameters.collision.tolerance_m, parameters.collision.max_tolerance_m);
      error(root->GetLineNum(), buffer);
    }
    const double max_pieces = number(root, {"max_collision_pieces", 1.0, 10000.0, static_cast<double>(defaults.max_pieces)});
    if (max_pieces != std::floor(max_pieces)) {
      error(root->GetLineNum(), "max_collision_pieces=\"" + std::string(root->Attribute("max_collision_pieces")) +
                                    "\" must be a whole number in [1, 10000]");
    }
    parameters.collision.max_pieces = static_cast<int>(max_pieces);

    PolygonWithHoles shape;
    const XMLElement* outline = nullptr;
    const XMLElement* silhouette = nullptr;
    std::vector<const XMLElement*> holes;
    for (const XMLElement* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      const auto once = [&](const XMLElement*& slot) {
        if (slot) error(child->GetLineNum(), "a second <" + tag + ">: an object has one");
        slot = child;
      };
      if (tag == "outline") {
        once(outline);
      } else if (tag == "hole") {
        holes.push_back(child);
      } else if (tag == "silhouette") {
        once(silhouette);
      } else {
        error(child->GetLineNum(), "unknown element <" + tag + ">; expected <outline>, <hole> or <silhouette>");
      }
    }
    if (outline && silhouette) {
      error(silhouette->GetLineNum(), "give either <outline> (and <hole>s) or <silhouette>, not both");
    } else if (silhouette && !holes.empty()) {
      error(holes.front()->GetLineNum(), "<hole> goes with <outline>; a <silhouette> brings its own holes");
    } else if (outline) {
      check_attributes(outline, {});
      shape.outer = ring(outline);
      for (const XMLElement* hole : holes) {
        check_attributes(hole, {});
        shape.holes.push_back(ring(hole));
      }
    } else if (silhouette) {
      shape = traced(silhouette);
    } else {
      error(root->GetLineNum(), "<object> needs an <outline> or a <silhouette>");
    }
    if (!errors_.empty()) return finish();
    ObjectLoad load = make_object_model(parameters, std::move(shape), file_, where(root->GetLineNum()));
    errors_.insert(errors_.end(), load.errors.begin(), load.errors.end());
    if (!errors_.empty()) return finish();
    return load;
  }

 private:
  std::string where(int line) const {
    return line > 0 ? file_.string() + ":" + std::to_string(line) : file_.string();
  }
  void error(int line, const std::string& message) { errors_.push_back(where(line) + ": " + message); }

  ObjectLoad finish() {
    ObjectLoad load;
    load.errors = std::move(errors_);
    return load;
  }

  static bool valid_name(const std::string& name) {
    for (const char c : name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    }
    return true;
  }

  void check_attributes(const XMLElement* element, const std::set<std::string>& known) {
    for (const XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      if (known.count(a->Name())) continue;
      std::string allowed;
      for (const std::string& k : known) allowed += (allowed.empty() ? "" : ", ") + k;
      error(element->GetLineNum(), "unknown attribute " + std::string(a->Name()) + " on <" + element->Name() + ">" +
                                       (allowed.empty() ? std::string("; it takes none") : "; expected one of " + allowed));
    }
  }

  double number(const XMLElement* element, const NumberRule& rule) {
    const char* text = element->Attribute(rule.name);
    if (text == nullptr) {
      if (rule.fallback) return *rule.fallback;
      error(element->GetLineNum(), "<" + std::string(element->Name()) + "> needs " + rule.name + "=\"...\" in " + range_text(rule));
      return 0.0;
    }
    const std::optional<double> value = detail::parse_number(text);
    if (!value || *value < rule.min || *value > rule.max) {
      error(element->GetLineNum(), std::string(rule.name) + "=\"" + text + "\" must be a number in " + range_text(rule));
      return 0.0;
    }
    return *value;
  }

  Ring ring(const XMLElement* element) {
    std::string problem;
    const std::optional<std::vector<double>> values = detail::parse_number_list(element->GetText(), &problem);
    const std::string tag = std::string("<") + element->Name() + ">";
    if (!values) {
      error(element->GetLineNum(), tag + ": " + problem);
      return {};
    }
    if (values->size() % 2 != 0) {
      error(element->GetLineNum(), tag + " has " + std::to_string(values->size()) + " numbers: give x y pairs");
      return {};
    }
    if (values->size() < 6) {
      error(element->GetLineNum(), tag + " has " + std::to_string(values->size() / 2) + " vertices, at least 3 are needed");
      return {};
    }
    Ring ring;
    for (std::size_t i = 0; i < values->size(); i += 2) {
      if (std::abs((*values)[i]) > kMaxCoordinateM || std::abs((*values)[i + 1]) > kMaxCoordinateM) {
        error(element->GetLineNum(), tag + ": vertex " + std::to_string(i / 2 + 1) + " is more than 10 m from the origin (coordinates are in metres)");
        return {};
      }
      ring.emplace_back((*values)[i], (*values)[i + 1]);
    }
    return ring;
  }

  PolygonWithHoles traced(const XMLElement* element) {
    check_attributes(element, {"file", "width_m", "metres_per_pixel", "simplify_px", "min_hole_px"});
    const int line = element->GetLineNum();
    const char* image = element->Attribute("file");
    if (image == nullptr || *image == '\0') error(line, "<silhouette> needs file=\"...\" (relative to the object file)");
    SilhouetteOptions options;
    const bool has_width = element->Attribute("width_m") != nullptr;
    const bool has_scale = element->Attribute("metres_per_pixel") != nullptr;
    if (has_width == has_scale) {
      error(line, "<silhouette> needs exactly one of width_m (longest side) and metres_per_pixel");
    } else if (has_width) {
      options.longest_side_m = number(element, {"width_m", 0.005, 2.0, std::nullopt});
    } else {
      options.metres_per_pixel = number(element, {"metres_per_pixel", 1e-6, 0.01, std::nullopt});
    }
    options.simplify_px = number(element, {"simplify_px", 0.0, 20.0, 1.0});
    options.min_hole_area_px = number(element, {"min_hole_px", 0.0, 1e6, 20.0});
    if (!errors_.empty()) return {};
    const std::filesystem::path path = file_.parent_path() / image;
    SilhouetteShape traced = load_silhouette(path, options);
    for (const std::string& problem : traced.errors) error(line, problem);
    return traced.shape ? *traced.shape : PolygonWithHoles{};
  }

  std::filesystem::path file_;
  std::vector<std::string> errors_;
};

}  // namespace

ObjectLoad load_object_file(const std::filesystem::path& file) { return ObjectFileReader(file).read(); }

}  // namespace agarre::sim
