#include "agarre/campaign/silhouette_objects.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

#include "agarre/sim/object_file.hpp"
#include "agarre/text/atomic_write.hpp"
#include "agarre/text/markup_escape.hpp"

namespace agarre::campaign {

namespace fs = std::filesystem;

namespace {

bool is_image(const fs::path& file) {
  static const std::set<std::string> extensions{".png", ".pgm", ".pbm", ".bmp", ".jpg", ".jpeg", ".tif", ".tiff", ".gif"};
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extensions.count(extension) > 0;
}

std::string object_name(const fs::path& image) {
  std::string name = image.stem().string();
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return name.empty() ? "silhouette" : name;
}

std::string object_xml(const std::string& name, const fs::path& image, const SilhouetteRule& rule) {
  std::ostringstream x;
  // No file name in the comment: a "--" in it would end the comment early.
  x << "<!-- Written by agarre-campaign from a silhouette image (docs/campaign.md, \"Any silhouette as an "
       "object\"). -->\n"
    << "<object name=\"" << name << "\" description=\"the silhouette " << text::escape_markup(image.filename().string())
    << "\" thickness_m=\"" << rule.thickness_m << "\" density_kg_m3=\"" << rule.density_kg_m3 << "\" friction=\""
    << rule.friction << "\">\n"
    << "  <silhouette file=\"" << text::escape_markup(image.string()) << "\" width_m=\"" << rule.longest_side_m
    << "\" simplify_px=\"" << rule.simplify_px << "\"/>\n"
    << "</object>\n";
  return x.str();
}

// Writes the object at the rule's longest side, or smaller when that makes it too wide for the
// gripper, and loads it back; the longest side used, or nullopt with `why`.
std::optional<double> write_and_check(const fs::path& file, const std::string& name, const fs::path& image,
                                      SilhouetteRule rule, std::string& why) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (const text::FileWrite written = text::write_file_atomically(file, object_xml(name, image, rule)); !written.ok)
      throw std::runtime_error(written.error);
    const sim::ObjectLoad load = sim::load_object_file(file);
    if (!load.model) {
      why = load.errors.empty() ? "it does not load" : load.errors.front();
      return std::nullopt;
    }
    const double width = load.model->min_width_m;
    if (width <= rule.max_min_width_m + 1e-9) return rule.longest_side_m;
    // Scale down to the millimetre below the size at which the narrowest width fits.
    rule.longest_side_m = std::floor(1000.0 * rule.longest_side_m * rule.max_min_width_m / width) / 1000.0;
    if (!(rule.longest_side_m > 0.0)) break;
  }
  why = "its narrowest width does not come under " + std::to_string(rule.max_min_width_m * 100.0) + " cm";
  return std::nullopt;
}

}  // namespace

SilhouetteObjects write_silhouette_objects(const fs::path& images, const fs::path& objects_dir,
                                           const SilhouetteRule& rule) {
  std::error_code error;
  if (!fs::is_directory(images, error)) throw std::runtime_error("--silhouettes: no folder " + images.string());
  fs::create_directories(objects_dir, error);
  if (error) throw std::runtime_error("cannot create " + objects_dir.string() + ": " + error.message());
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(images, error))
    if (entry.is_regular_file() && is_image(entry.path())) files.push_back(fs::absolute(entry.path()));
  if (error) throw std::runtime_error("cannot read " + images.string() + ": " + error.message());
  std::sort(files.begin(), files.end());

  SilhouetteObjects out;
  std::set<std::string> names;
  for (const fs::path& image : files) {
    std::string name = object_name(image);
    for (int k = 2; names.count(name); ++k) name = object_name(image) + "_" + std::to_string(k);
    const fs::path file = objects_dir / (name + ".xml");
    std::string why;
    const std::optional<double> longest = write_and_check(file, name, image, rule, why);
    if (!longest) {
      fs::remove(file, error);
      out.rejected.push_back(image.filename().string() + ": " + why);
      continue;
    }
    if (*longest < rule.longest_side_m) {
      std::ostringstream note;
      note << image.filename().string() << ": longest side " << *longest * 100.0 << " cm, so that its narrowest width is at most "
           << rule.max_min_width_m * 100.0 << " cm";
      out.scaled_down.push_back(note.str());
    }
    names.insert(name);
    out.objects.push_back(name);
  }
  return out;
}

}  // namespace agarre::campaign
