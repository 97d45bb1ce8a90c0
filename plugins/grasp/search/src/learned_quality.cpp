#include "agarre/grasp/learned_quality.hpp"

#include <tinyxml2.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace agarre::grasp {

namespace {

constexpr std::array<std::pair<QualityFeature, std::string_view>, 7> kFeatures{{
    {QualityFeature::q_alpha, "q_alpha"},
    {QualityFeature::q_beta, "q_beta"},
    {QualityFeature::q_gamma, "q_gamma"},
    {QualityFeature::failing, "failing"},
    {QualityFeature::opening_rel, "opening_rel"},
    {QualityFeature::size_rel, "size_rel"},
    {QualityFeature::opening_over_size, "opening_over_size"},
}};

std::string joined_names() {
  std::string out;
  for (const auto& name : quality_feature_names()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

double ratio(double num, double den) { return den > 0.0 ? num / den : 0.0; }

// Collects "file:line: sentence" errors.
struct Errors {
  const std::string& file;
  std::vector<std::string>& list;
  void add(int line, const std::string& what) { list.push_back(file + ":" + std::to_string(line) + ": " + what); }
};

// A finite number from attribute `name` of `e`; nullopt with an error when missing or not one.
std::optional<double> number(const tinyxml2::XMLElement& e, const char* name, Errors& errors) {
  const char* text = e.Attribute(name);
  const std::string where = "<" + std::string(e.Name()) + "> ";
  if (!text) {
    errors.add(e.GetLineNum(), where + "needs " + name + "=\"...\" (a number)");
    return std::nullopt;
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  while (end && *end == ' ') ++end;
  if (end == text || (end && *end != '\0') || errno == ERANGE || !std::isfinite(value)) {
    errors.add(e.GetLineNum(), where + name + "=\"" + text + "\" is not a finite number");
    return std::nullopt;
  }
  return value;
}

void check_attributes(const tinyxml2::XMLElement& e, const std::set<std::string>& allowed, Errors& errors) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    if (allowed.count(a->Name())) continue;
    std::string expected;
    for (const auto& name : allowed) expected += (expected.empty() ? "" : ", ") + name;
    errors.add(e.GetLineNum(), "<" + std::string(e.Name()) + "> has no attribute " + a->Name() + "; expected " + expected);
  }
}

// "--" may not stand in a comment.
std::string xml_comment(std::string text) {
  for (auto at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text.replace(at, 2, "- -");
  return text;
}

}  // namespace

std::string_view to_string(QualityFeature feature) {
  for (const auto& [f, name] : kFeatures)
    if (f == feature) return name;
  return "unknown";
}

std::optional<QualityFeature> quality_feature_from(std::string_view name) {
  for (const auto& [f, n] : kFeatures)
    if (n == name) return f;
  return std::nullopt;
}

const std::vector<std::string>& quality_feature_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [f, name] : kFeatures) out.emplace_back(name);
    return out;
  }();
  return names;
}

double feature_value(QualityFeature feature, const GraspEvaluation& e, const QualityContext& context) {
  switch (feature) {
    case QualityFeature::q_alpha: return e.q_alpha;
    case QualityFeature::q_beta: return e.q_beta;
    case QualityFeature::q_gamma: return e.q_gamma;
    case QualityFeature::failing: return e.failing;
    case QualityFeature::opening_rel: return ratio(e.opening_px, context.max_opening_px);
    case QualityFeature::size_rel: return ratio(context.object_size_px, context.max_opening_px);
    case QualityFeature::opening_over_size: return ratio(e.opening_px, context.object_size_px);
  }
  return 0.0;
}

double LearnedQuality::logit(const GraspEvaluation& evaluation, const QualityContext& context) const {
  double z = intercept;
  for (const QualityTerm& t : terms) z += t.weight * (feature_value(t.feature, evaluation, context) - t.mean) / t.scale;
  return z;
}

double LearnedQuality::probability(const GraspEvaluation& evaluation, const QualityContext& context) const {
  return 1.0 / (1.0 + std::exp(-logit(evaluation, context)));
}

bool learned_better(const GraspEvaluation& a, const GraspEvaluation& b, const LearnedQuality& model,
                    const QualityContext& context) {
  if (a.feasible != b.feasible) return a.feasible;
  const double za = model.logit(a, context), zb = model.logit(b, context);
  if (za != zb) return za > zb;
  return better(a, b);
}

QualityModelLoad parse_quality_model(std::string_view xml, const std::string& file_name) {
  QualityModelLoad out;
  Errors errors{file_name, out.errors};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    errors.add(doc.ErrorLineNum(), std::string("not well-formed XML (") + doc.ErrorName() + ")");
    return out;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "quality_model") {
    errors.add(root ? root->GetLineNum() : 1,
               "the root element is <" + std::string(root ? root->Name() : "") + ">, expected <quality_model>");
    return out;
  }
  check_attributes(*root, {"version"}, errors);
  const char* version = root->Attribute("version");
  if (!version || std::string_view(version) != "1")
    errors.add(root->GetLineNum(), std::string("<quality_model> version=\"") + (version ? version : "") +
                                       "\" is not supported; this build reads version=\"1\"");
  LearnedQuality model;
  model.source = file_name;
  int intercepts = 0, term_elements = 0;
  std::set<QualityFeature> seen;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "intercept") {
      check_attributes(*e, {"value"}, errors);
      if (++intercepts > 1) errors.add(e->GetLineNum(), "a second <intercept>: a model has one");
      if (const auto v = number(*e, "value", errors)) model.intercept = *v;
    } else if (tag == "term") {
      ++term_elements;
      check_attributes(*e, {"feature", "mean", "scale", "weight"}, errors);
      QualityTerm term;
      const char* name = e->Attribute("feature");
      const auto feature = name ? quality_feature_from(name) : std::nullopt;
      if (!name) {
        errors.add(e->GetLineNum(), "<term> needs feature=\"...\"; one of " + joined_names());
      } else if (!feature) {
        errors.add(e->GetLineNum(), "<term> feature=\"" + std::string(name) + "\" is not a measure; expected one of " +
                                        joined_names());
      } else if (!seen.insert(*feature).second) {
        errors.add(e->GetLineNum(), "<term> feature=\"" + std::string(name) + "\" a second time: each feature has one term");
      } else {
        term.feature = *feature;
      }
      const auto mean = number(*e, "mean", errors);
      const auto scale = number(*e, "scale", errors);
      const auto weight = number(*e, "weight", errors);
      if (scale && !(*scale > 0.0))
        errors.add(e->GetLineNum(), "<term> scale=\"" + std::string(e->Attribute("scale")) + "\" must be positive");
      if (mean && scale && weight) {
        term.mean = *mean;
        term.scale = *scale;
        term.weight = *weight;
        if (feature) model.terms.push_back(term);
      }
    } else if (tag == "split") {
      check_attributes(*e, {"train", "test"}, errors);
    } else if (tag == "fit") {
      // Free attributes: what the fit reports about itself, not read.
    } else {
      errors.add(e->GetLineNum(), "unknown element <" + tag + ">; expected <intercept>, <term>, <split> or <fit>");
    }
  }
  if (intercepts == 0) errors.add(root->GetLineNum(), "<quality_model> needs an <intercept value=\"...\"/>");
  if (term_elements == 0) errors.add(root->GetLineNum(), "<quality_model> needs at least one <term feature=\"...\"/>");
  if (out.errors.empty()) out.model = std::move(model);
  return out;
}

QualityModelLoad load_quality_model(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    QualityModelLoad out;
    out.errors.push_back(file.string() + ": cannot open the quality model file (a path relative to the current directory)");
    return out;
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return parse_quality_model(text.str(), file.string());
}

std::string quality_model_xml(const LearnedQuality& model, const std::string& comment, const std::string& split_train,
                              const std::string& split_test,
                              const std::vector<std::pair<std::string, std::string>>& fit_attributes) {
  // tinyxml2 escapes the attributes and writes doubles with 17 digits (they read back exactly).
  tinyxml2::XMLPrinter x;
  x.PushHeader(false, true);
  if (!comment.empty()) x.PushComment((" " + xml_comment(comment) + " ").c_str());
  x.OpenElement("quality_model");
  x.PushAttribute("version", "1");
  x.OpenElement("intercept");
  x.PushAttribute("value", model.intercept);
  x.CloseElement();
  for (const QualityTerm& t : model.terms) {
    x.OpenElement("term");
    x.PushAttribute("feature", std::string(to_string(t.feature)).c_str());
    x.PushAttribute("mean", t.mean);
    x.PushAttribute("scale", t.scale);
    x.PushAttribute("weight", t.weight);
    x.CloseElement();
  }
  if (!split_train.empty() || !split_test.empty()) {
    x.OpenElement("split");
    x.PushAttribute("train", split_train.c_str());
    x.PushAttribute("test", split_test.c_str());
    x.CloseElement();
  }
  if (!fit_attributes.empty()) {
    x.OpenElement("fit");
    for (const auto& [name, value] : fit_attributes) x.PushAttribute(name.c_str(), value.c_str());
    x.CloseElement();
  }
  x.CloseElement();
  return x.CStr();
}

}  // namespace agarre::grasp
