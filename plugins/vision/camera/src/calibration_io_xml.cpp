#include "agarre/vision/calibration_io_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <span>

#include "agarre/text/markup_escape.hpp"
#include "calibration_checks.hpp"
#include "diagnostic_sink.hpp"
#include "number_format.hpp"
#include "xml_errors.hpp"

namespace agarre::vision {
namespace {

using tinyxml2::XMLElement;

constexpr const char* kFormatVersion = "1";

struct AttributeSpec {
  const char* name;
  bool required;
  const char* meaning;  // for messages: what the value is and in which unit
};

constexpr AttributeSpec kHeadAttributes[] = {
    {"version", false, "format version, 1"},
    {"name", false, "free text"},
    {"baseline_m", true, "baseline b_{l,r} in metres"},
};
constexpr AttributeSpec kCameraAttributes[] = {{"name", true, "'left' or 'right'"}};
constexpr AttributeSpec kIntrinsicsAttributes[] = {
    {"u0_px", true, "principal point u0 in pixels"}, {"v0_px", true, "principal point v0 in pixels"},
    {"f_m", true, "focal length f in metres"},       {"ku", false, "scale factor k_u, default 1"},
    {"kv", false, "scale factor k_v, default 1"},    {"du_m", true, "pixel length d_u in metres"},
    {"dv_m", true, "pixel length d_v in metres"},
};
constexpr AttributeSpec kImageAttributes[] = {
    {"width_px", true, "image width dim_u in pixels"},
    {"height_px", true, "image height dim_v in pixels"},
};
// ^cT_e (eq. 4.19; beta and gamma extend it to eq. 4.18) and ^rT_l (eq. 4.1).
constexpr AttributeSpec kConfigurationAttributes[] = {
    {"tx_m", true, "translation t_x in metres"},
    {"ty_m", true, "translation t_y in metres"},
    {"tz_m", true, "translation t_z in metres"},
    {"alpha_rad", true, "rotation alpha about Z in radians"},
    {"beta_rad", false, "rotation beta about Y in radians, default 0"},
    {"gamma_rad", false, "rotation gamma about X in radians, default 0"},
};
constexpr AttributeSpec kTransformAttributes[] = {
    {"tx_m", true, "translation t_x in metres"},
    {"ty_m", true, "translation t_y in metres"},
    {"tz_m", true, "translation t_z in metres"},
    {"alpha_rad", false, "rotation alpha about Z in radians, default 0"},
    {"beta_rad", false, "rotation beta about Y in radians, default 0"},
    {"gamma_rad", false, "rotation gamma about X in radians, default 0"},
};

std::string tag(const XMLElement* e) { return "<" + std::string(e->Name()) + ">"; }

std::string name_list(std::span<const AttributeSpec> specs) {
  std::string out;
  for (const auto& s : specs) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

class XmlCalibrationReader {
 public:
  explicit XmlCalibrationReader(DiagnosticSink& sink) : sink_(sink) {}

  std::optional<StereoCalibration> read(const std::string& text) {
    // tinyxml2 calls text before the first element a malformed text node; say what it is instead.
    const std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // UTF-8 byte order mark
    const std::size_t first = text.find_first_not_of(" \t\r\n", start);
    if (first != std::string::npos && text[first] != '<') {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(first), '\n'));
      sink_.error("not an XML document: it does not start with '<'", line);
      return std::nullopt;
    }
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      sink_.error("malformed XML: " + describe_xml_error(doc), doc.ErrorLineNum());
      return std::nullopt;
    }
    const XMLElement* root = doc.RootElement();
    if (!root) {
      sink_.error("no element in the document", 1);
      return std::nullopt;
    }
    if (std::string(root->Name()) != "stereo_head") {
      sink_.error("the root element is " + tag(root) + ", expected <stereo_head>", root->GetLineNum());
      return std::nullopt;
    }
    if (const XMLElement* extra = root->NextSiblingElement()) {
      sink_.error("a second top-level element " + tag(extra) + ": the file holds one <stereo_head>",
                  extra->GetLineNum());
    }
    return read_head(root);
  }

 private:
  DiagnosticSink& sink_;

  // Reports attributes not in `specs`; true when there are none.
  bool check_attributes(const XMLElement* e, std::span<const AttributeSpec> specs) {
    bool ok = true;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      const bool known =
          std::any_of(specs.begin(), specs.end(), [&](const AttributeSpec& s) { return name == s.name; });
      if (!known) {
        sink_.error(tag(e) + " has an unknown attribute '" + name + "'; expected " + name_list(specs), e->GetLineNum());
        ok = false;
      }
    }
    return ok;
  }

  static const AttributeSpec& spec(std::span<const AttributeSpec> specs, std::string_view name) {
    for (const auto& s : specs)
      if (name == s.name) return s;
    return specs.front();  // not reached: callers name attributes of their own table
  }

  // A finite number; `fallback` when the optional attribute is absent.
  std::optional<double> number(const XMLElement* e, std::span<const AttributeSpec> specs, std::string_view name,
                               double fallback = 0.0) {
    const AttributeSpec& s = spec(specs, name);
    const char* raw = e->Attribute(s.name);
    if (!raw) {
      if (!s.required) return fallback;
      sink_.error(tag(e) + " is missing " + s.name + " (" + s.meaning + ")", e->GetLineNum());
      return std::nullopt;
    }
    std::string_view text = raw;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(value)) {
      sink_.error(tag(e) + " " + s.name + " is '" + raw + "', expected a finite number (" + s.meaning + ")",
                  e->GetLineNum());
      return std::nullopt;
    }
    return value;
  }

  std::optional<int> positive_whole(const XMLElement* e, std::span<const AttributeSpec> specs, std::string_view name) {
    const auto value = number(e, specs, name);
    if (!value) return std::nullopt;
    if (!(*value >= 1.0 && *value <= 1e6) || std::floor(*value) != *value) {
      const AttributeSpec& s = spec(specs, name);
      sink_.error(tag(e) + " " + s.name + " is '" + e->Attribute(s.name) + "', expected a positive whole number (" +
                      s.meaning + ")",
                  e->GetLineNum());
      return std::nullopt;
    }
    return static_cast<int>(*value);
  }

  // The single child `name` of `parent`: reports a missing (when required) or repeated one.
  const XMLElement* only_child(const XMLElement* parent, const char* name, bool required, const std::string& where) {
    const XMLElement* first = parent->FirstChildElement(name);
    if (!first) {
      if (required) sink_.error(where + " has no <" + name + ">", parent->GetLineNum());
      return nullptr;
    }
    if (const XMLElement* second = first->NextSiblingElement(name)) {
      sink_.error("a second <" + std::string(name) + "> in " + where + "; there must be one", second->GetLineNum());
    }
    return first;
  }

  void check_children(const XMLElement* parent, std::initializer_list<const char*> allowed, const std::string& where) {
    for (const XMLElement* c = parent->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || name == a;
        list += (list.empty() ? "<" : ", <") + std::string(a) + ">";
      }
      if (!known) sink_.error("unknown element " + tag(c) + " in " + where + "; expected " + list, c->GetLineNum());
    }
  }

  struct CameraRead {
    std::optional<CameraIntrinsics> intrinsics;
    std::optional<CameraConfiguration> configuration;
    int line = 0;
    int image_line = 0;
  };

  CameraRead read_camera(const XMLElement* e, const std::string& side) {
    CameraRead out;
    out.line = e->GetLineNum();
    const std::string where = "<camera name=\"" + side + "\">";
    check_children(e, {"intrinsics", "image", "configuration"}, where);
    const XMLElement* in = only_child(e, "intrinsics", true, where);
    const XMLElement* image = only_child(e, "image", true, where);
    const XMLElement* config = only_child(e, "configuration", false, where);
    CameraIntrinsics c;
    bool ok = in && image;
    if (in) {
      check_attributes(in, kIntrinsicsAttributes);
      const auto u0 = number(in, kIntrinsicsAttributes, "u0_px");
      const auto v0 = number(in, kIntrinsicsAttributes, "v0_px");
      const auto f = number(in, kIntrinsicsAttributes, "f_m");
      const auto ku = number(in, kIntrinsicsAttributes, "ku", 1.0);
      const auto kv = number(in, kIntrinsicsAttributes, "kv", 1.0);
      const auto du = number(in, kIntrinsicsAttributes, "du_m");
      const auto dv = number(in, kIntrinsicsAttributes, "dv_m");
      if (u0 && v0 && f && ku && kv && du && dv) {
        c.u0_px = *u0;
        c.v0_px = *v0;
        c.f_m = *f;
        c.ku = *ku;
        c.kv = *kv;
        c.du_m = *du;
        c.dv_m = *dv;
      } else {
        ok = false;
      }
    }
    if (image) {
      out.image_line = image->GetLineNum();
      check_attributes(image, kImageAttributes);
      const auto w = positive_whole(image, kImageAttributes, "width_px");
      const auto h = positive_whole(image, kImageAttributes, "height_px");
      if (w && h) {
        c.width_px = *w;
        c.height_px = *h;
      } else {
        ok = false;
      }
    }
    if (ok) {
      for (const auto& p : c.problems()) {
        sink_.error(side + " camera: " + p, in->GetLineNum());
        ok = false;
      }
    }
    if (ok) {
      warn_if_principal_point_off_image(c, side + " camera", sink_, in->GetLineNum());
      out.intrinsics = c;
    }
    if (config) {
      check_attributes(config, kConfigurationAttributes);
      const auto tx = number(config, kConfigurationAttributes, "tx_m");
      const auto ty = number(config, kConfigurationAttributes, "ty_m");
      const auto tz = number(config, kConfigurationAttributes, "tz_m");
      const auto alpha = number(config, kConfigurationAttributes, "alpha_rad");
      const auto beta = number(config, kConfigurationAttributes, "beta_rad");
      const auto gamma = number(config, kConfigurationAttributes, "gamma_rad");
      if (tx && ty && tz && alpha && beta && gamma)
        out.configuration = CameraConfiguration{*tx, *ty, *tz, *alpha, *beta, *gamma};
    }
    return out;
  }

  std::optional<StereoCalibration> read_head(const XMLElement* root) {
    const int root_line = root->GetLineNum();
    check_attributes(root, kHeadAttributes);
    if (const char* version = root->Attribute("version"); version && std::string(version) != kFormatVersion) {
      sink_.error(
          "<stereo_head> version is '" + std::string(version) + "'; this reader knows version " + kFormatVersion,
          root_line);
      return std::nullopt;
    }
    StereoCalibration calibration;
    if (const char* name = root->Attribute("name")) calibration.name = name;
    const auto baseline = number(root, kHeadAttributes, "baseline_m");
    check_children(root, {"camera", "right_from_left"}, "<stereo_head>");

    std::optional<CameraRead> cameras[2];  // left, right
    for (const XMLElement* e = root->FirstChildElement("camera"); e; e = e->NextSiblingElement("camera")) {
      check_attributes(e, kCameraAttributes);
      const char* side = e->Attribute("name");
      if (!side) {
        sink_.error("<camera> is missing name ('left' or 'right')", e->GetLineNum());
        continue;
      }
      const std::string s = side;
      if (s != "left" && s != "right") {
        sink_.error("<camera> name is '" + s + "', expected 'left' or 'right'", e->GetLineNum());
        continue;
      }
      auto& slot = cameras[s == "left" ? 0 : 1];
      if (slot) {
        sink_.error("a second <camera name=\"" + s + "\">; there must be one", e->GetLineNum());
        continue;
      }
      slot = read_camera(e, s);
    }
    for (int i = 0; i < 2; ++i) {
      if (!cameras[i]) sink_.error(std::string("no <camera name=\"") + (i == 0 ? "left" : "right") + "\">", root_line);
    }

    std::optional<RigidTransform> right_from_left;
    int transform_line = root_line;
    if (const XMLElement* t = only_child(root, "right_from_left", false, "<stereo_head>")) {
      transform_line = t->GetLineNum();
      check_attributes(t, kTransformAttributes);
      const auto tx = number(t, kTransformAttributes, "tx_m");
      const auto ty = number(t, kTransformAttributes, "ty_m");
      const auto tz = number(t, kTransformAttributes, "tz_m");
      const auto alpha = number(t, kTransformAttributes, "alpha_rad");
      const auto beta = number(t, kTransformAttributes, "beta_rad");
      const auto gamma = number(t, kTransformAttributes, "gamma_rad");
      if (tx && ty && tz && alpha && beta && gamma)
        right_from_left = RigidTransform::from_rpy({*tx, *ty, *tz}, {*alpha, *beta, *gamma});
    }
    if (sink_.has_errors() || !baseline) return std::nullopt;

    const CameraRead& left = *cameras[0];
    const CameraRead& right = *cameras[1];
    calibration.head.left = *left.intrinsics;
    calibration.head.right = *right.intrinsics;
    calibration.head.baseline_m = *baseline;
    calibration.head.right_from_left = right_from_left;
    if (left.configuration.has_value() != right.configuration.has_value()) {
      const bool only_left = left.configuration.has_value();
      sink_.error(std::string("only the ") + (only_left ? "left" : "right") +
                      " camera has a <configuration>; give both cameras one, or neither",
                  only_left ? right.line : left.line);
      return std::nullopt;
    }
    calibration.left_configuration = left.configuration;
    calibration.right_configuration = right.configuration;

    const auto& l = calibration.head.left;
    const auto& r = calibration.head.right;
    if (l.width_px != r.width_px || l.height_px != r.height_px) {
      sink_.error("left and right image sizes differ (" + std::to_string(l.width_px) + "x" +
                      std::to_string(l.height_px) + " vs " + std::to_string(r.width_px) + "x" +
                      std::to_string(r.height_px) + ")",
                  right.image_line);
      return std::nullopt;
    }
    // The remaining head checks concern the baseline (root element) or ^rT_l (its element).
    auto line_for = [&](const std::string& message) {
      return message.rfind("right_from_left", 0) == 0 ? transform_line : root_line;
    };
    for (auto& p : calibration.head.problems()) sink_.error(p, line_for(p));
    for (auto& w : calibration.head.warnings()) sink_.warning(w, line_for(w));
    if (sink_.has_errors()) return std::nullopt;
    return calibration;
  }
};

void append_attribute(std::string& out, const char* name, double value) {
  out += " ";
  out += name;
  out += "=\"" + format_number(value) + "\"";
}

void append_camera(std::string& out, const char* side, const CameraIntrinsics& c,
                   const std::optional<CameraConfiguration>& config) {
  out += std::string("  <camera name=\"") + side + "\">\n    <intrinsics";
  append_attribute(out, "u0_px", c.u0_px);
  append_attribute(out, "v0_px", c.v0_px);
  append_attribute(out, "f_m", c.f_m);
  append_attribute(out, "ku", c.ku);
  append_attribute(out, "kv", c.kv);
  append_attribute(out, "du_m", c.du_m);
  append_attribute(out, "dv_m", c.dv_m);
  out += "/>\n    <image width_px=\"" + std::to_string(c.width_px) + "\" height_px=\"" + std::to_string(c.height_px) +
         "\"/>\n";
  if (config) {
    out += "    <configuration";
    append_attribute(out, "tx_m", config->tx_m);
    append_attribute(out, "ty_m", config->ty_m);
    append_attribute(out, "tz_m", config->tz_m);
    append_attribute(out, "alpha_rad", config->alpha_rad);
    append_attribute(out, "beta_rad", config->beta_rad);
    append_attribute(out, "gamma_rad", config->gamma_rad);
    out += "/>\n";
  }
  out += "  </camera>\n";
}

}  // namespace

CalibrationRead<StereoCalibration> read_stereo_calibration_xml(const std::filesystem::path& file) {
  CalibrationRead<StereoCalibration> result;
  DiagnosticSink sink(file.string(), result.diagnostics);
  if (const auto text = read_calibration_file(file, sink)) result.model = XmlCalibrationReader(sink).read(*text);
  return result;
}

CalibrationRead<StereoCalibration> parse_stereo_calibration_xml(const std::string& text,
                                                                const std::string& source_name) {
  CalibrationRead<StereoCalibration> result;
  DiagnosticSink sink(source_name, result.diagnostics);
  if (check_not_blank(text, sink)) result.model = XmlCalibrationReader(sink).read(text);
  return result;
}

std::string format_stereo_calibration_xml(const StereoCalibration& calibration) {
  std::string out = "<?xml version=\"1.0\"?>\n<!-- agarre stereo head calibration (docs/calibration.md) -->\n";
  out += "<stereo_head version=\"";
  out += kFormatVersion;
  out += '"';
  if (!calibration.name.empty()) out += " name=\"" + text::escape_markup(calibration.name) + "\"";
  append_attribute(out, "baseline_m", calibration.head.baseline_m);
  out += ">\n";
  append_camera(out, "left", calibration.head.left, calibration.left_configuration);
  append_camera(out, "right", calibration.head.right, calibration.right_configuration);
  if (const auto& t = calibration.head.right_from_left) {
    const RpyAngles a = t->rpy();
    out += "  <right_from_left";
    append_attribute(out, "tx_m", t->translation_m().x());
    append_attribute(out, "ty_m", t->translation_m().y());
    append_attribute(out, "tz_m", t->translation_m().z());
    append_attribute(out, "alpha_rad", a.alpha_rad);
    append_attribute(out, "beta_rad", a.beta_rad);
    append_attribute(out, "gamma_rad", a.gamma_rad);
    out += "/>\n";
  }
  out += "</stereo_head>\n";
  return out;
}

bool write_stereo_calibration_xml(const StereoCalibration& calibration, const std::filesystem::path& file,
                                  std::string* error) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (out) out << format_stereo_calibration_xml(calibration);
  if (!out) {
    if (error) *error = file.string() + ": cannot write the file";
    return false;
  }
  return true;
}

}  // namespace agarre::vision
