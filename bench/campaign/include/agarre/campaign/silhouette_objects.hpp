// Any folder of binary silhouette images as campaign objects (issue 24): each image becomes an
// object file by one documented rule (docs/campaign.md, "Any silhouette as an object"), and only
// what no parallel gripper of the robot's size could hold is refused, with the reason.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace agarre::campaign {

// The rule that turns an image into an object (thesis §1.2.1: the extrusion of its silhouette).
struct SilhouetteRule {
  double longest_side_m = 0.10;   // the bounding box's longest side, whatever the image's size
  double thickness_m = 0.012;     // a flat object: a wooden toy piece
  double density_kg_m3 = 700.0;   // wood
  double friction = 0.7;          // wood on the fingers' rubber; the campaign's perturbation redraws it
  double simplify_px = 1.0;       // outline simplification of the traced image, px
  // The fingers must close across the object somewhere, and the target generator refuses a grasp
  // wider than the landmark segment, the gripper's opening at the target (87 mm floating, 89.4 mm
  // with the arm): the narrowest width at most this, the landmark less what the search's width at
  // its depth estimate and the stereo width of the same grasp differ by (up to 3 %) and the
  // search's grasp being a little off the narrowest direction. A silhouette wider than this at
  // longest_side_m is scaled down until it is not.
  double max_min_width_m = 0.08;
};

struct SilhouetteObjects {
  std::vector<std::string> objects;   // the object names written, sorted
  std::vector<std::string> rejected;     // "image: why", one per refused image
  std::vector<std::string> scaled_down;  // "image: longest side ...", those made smaller than the rule's side
};

// The image files of `images` (png, pgm, bmp, jpg, tif; not recursive), as object files
// `<name>.xml` in `objects_dir` (created), the name being the image's file stem with anything
// but letters, digits, '-' and '_' replaced by '_'. Each file is loaded back as the simulation
// will load it; one that does not load (no object in the image, an outline the loader refuses) is
// removed and listed in `rejected`; one too wide for the gripper at the rule's longest side is
// made smaller and listed in `scaled_down`. Throws std::runtime_error when a folder cannot be read or written.
SilhouetteObjects write_silhouette_objects(const std::filesystem::path& images, const std::filesystem::path& objects_dir,
                                           const SilhouetteRule& rule = {});

}  // namespace agarre::campaign
