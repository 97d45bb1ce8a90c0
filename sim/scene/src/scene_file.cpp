// Reading the scene file (scene.hpp, docs/sim.md "Scene file").
#include <tinyxml2.h>

#include <fstream>
#include <sstream>

#include "agarre/sim/scene.hpp"
#include "agarre/sim/xml_reader.hpp"

namespace agarre::sim {

namespace {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

constexpr NumberRange kUnit{0.0, 1.0};
constexpr NumberRange kPositive{1e-9, 1e300};
constexpr NumberRange kNonNegative{0.0, 1e300};
constexpr NumberRange kAngle{-100.0, 100.0};
constexpr NumberRange kWorkspace{-10.0, 10.0};

class SceneReader {
 public:
  SceneReader(std::string source, fs::path base_dir) : problems_(std::move(source)), base_dir_(std::move(base_dir)) {}

  SceneLoad read(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      problems_.error(doc.ErrorLineNum(), std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "?"));
      return result(std::nullopt);
    }
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "scene") {
      problems_.error(root ? root->GetLineNum() : 1,
                      std::string("the root element is <") + (root ? root->Name() : "") + ">, expected <scene>");
      return result(std::nullopt);
    }
    Scene scene;
    read_root(*root, scene);
    check_children(*root, {"physics", "table", "light", "robot", "gripper", "stereo_head", "object", "variation"},
                   problems_);
    if (const XMLElement* e = single(*root, "physics")) read_physics(*e, scene.physics);
    if (const XMLElement* e = single(*root, "table")) read_table(*e, scene.table);
    if (const XMLElement* e = single(*root, "light")) read_light(*e, scene.light);
    if (const XMLElement* e = single(*root, "robot")) read_robot(*e, scene.robot);
    if (const XMLElement* e = single(*root, "gripper")) read_gripper(*e, scene.gripper);
    if (const XMLElement* e = single(*root, "stereo_head")) read_stereo_head(*e, scene.stereo_head);
    for (const XMLElement* e = root->FirstChildElement("object"); e; e = e->NextSiblingElement("object"))
      read_object(*e, scene);
    if (scene.objects.empty()) problems_.error(root->GetLineNum(), "<scene> has no <object>: there is nothing to grasp");
    if (const XMLElement* e = single(*root, "variation")) read_variation(*e, scene.variation);
    return result(std::move(scene));
  }

  void error(int line, const std::string& message) { problems_.error(line, message); }

 private:
  SceneLoad result(std::optional<Scene> scene) {
    SceneLoad out;
    out.errors = problems_.errors();
    if (out.errors.empty()) out.scene = std::move(scene);
    return out;
  }

  const XMLElement* single(const XMLElement& parent, const char* name) {
    const XMLElement* first = parent.FirstChildElement(name);
    if (first)
      if (const XMLElement* second = first->NextSiblingElement(name))
        problems_.error(second->GetLineNum(), std::string("a second <") + name + "> in <scene>; there may be one");
    return first;
  }

  // A path relative to the scene file's folder, checked to exist.
  fs::path file_path(XmlElementReader& r, const char* attribute, const std::string& value) {
    fs::path p(value);
    if (p.is_relative()) p = base_dir_ / p;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      problems_.error(r.line(), r.tag() + " " + attribute + " '" + value + "' is not a file (looked for " +
                                    p.lexically_normal().string() + ")");
    return p.lexically_normal();
  }

  void read_root(const XMLElement& e, Scene& s) {
    XmlElementReader r(e, problems_);
    const int version = r.whole("version", 1, 1, 1000, "the scene format version");
    if (version != 1) problems_.error(r.line(), "<scene> version " + std::to_string(version) + " is not known; this build reads version 1");
    s.name = r.text("name", "");
    s.seed = static_cast<std::uint64_t>(r.number("seed", 1.0, {0.0, 9007199254740991.0}, "the random seed"));
  }

  void read_physics(const XMLElement& e, ScenePhysics& p) {
    XmlElementReader r(e, problems_);
    p.time_step_s = r.number("time_step_s", p.time_step_s, {1e-5, 0.02}, "the fixed physics time step, s");
    p.solver_iterations = r.whole("solver_iterations", p.solver_iterations, 1, 1000, "constraint solver iterations per step");
    p.gravity_mps2 = r.number("gravity_mps2", p.gravity_mps2, {0.0, 100.0}, "gravity, m/s^2, pointing down");
  }

  void read_table(const XMLElement& e, SceneTable& t) {
    XmlElementReader r(e, problems_);
    t.size_m.x() = r.number("size_x_m", t.size_m.x(), {0.1, 20.0}, "the table top's length along X, m");
    t.size_m.y() = r.number("size_y_m", t.size_m.y(), {0.1, 20.0}, "the table top's width along Y, m");
    t.centre_m.x() = r.number("centre_x_m", t.centre_m.x(), kWorkspace, "the table top's centre along X, m");
    t.centre_m.y() = r.number("centre_y_m", t.centre_m.y(), kWorkspace, "the table top's centre along Y, m");
    t.thickness_m = r.number("thickness_m", t.thickness_m, {0.005, 1.0}, "the table top's thickness, m");
    t.friction = r.number("friction", t.friction, {0.0, 10.0}, "friction coefficient of the table top");
    t.grey = r.number("grey", t.grey, kUnit, "albedo of the table top, 0..1");
    const std::string texture = r.choice("texture", "noise", {"none", "checker", "noise"});
    t.texture = texture == "none" ? TableTexture::none : texture == "checker" ? TableTexture::checker : TableTexture::noise;
    t.texture_contrast = r.number("texture_contrast", t.texture_contrast, kUnit, "contrast of the table texture, 0..1");
    t.texture_scale_m = r.number("texture_scale_m", t.texture_scale_m, {1e-4, 10.0}, "size of the texture's pattern, m");
  }

  void read_light(const XMLElement& e, SceneLight& l) {
    XmlElementReader r(e, problems_);
    l.direction = r.vector3("direction", l.direction, "direction towards the light, x y z");
    if (l.direction.norm() < 1e-9) {
      problems_.error(r.line(), "<light> direction is the zero vector");
      l.direction = Eigen::Vector3d::UnitZ();
    }
    l.direction.normalize();
    l.intensity = r.number("intensity", l.intensity, {0.0, 10.0}, "directional light intensity");
    l.ambient = r.number("ambient", l.ambient, {0.0, 10.0}, "ambient light intensity");
  }

  void read_robot(const XMLElement& e, SceneRobot& robot) {
    XmlElementReader r(e, problems_);
    robot.mode = r.choice("mode", "arm", {"arm", "floating"}) == "floating" ? SceneRobotMode::floating : SceneRobotMode::arm;
    if (r.has("urdf")) robot.urdf = file_path(r, "urdf", r.text("urdf", ""));
    robot.base_xyz_m = r.vector3("base_xyz_m", robot.base_xyz_m, "position of the arm's base in the world, m");
    robot.base_yaw_rad = r.number("base_yaw_rad", robot.base_yaw_rad, kAngle, "turn of the arm's base about Z, rad");
    robot.start_tcp_m = r.vector3("start_tcp_m", robot.start_tcp_m, "starting tool centre point in the world, m");
    robot.start_yaw_rad = r.number("start_yaw_rad", robot.start_yaw_rad, kAngle, "starting turn of the gripper about the vertical, rad");
    if (robot.start_tcp_m.z() <= 0.0)
      problems_.error(r.line(), "<robot> start_tcp_m has z = " + std::to_string(robot.start_tcp_m.z()) +
                                    ": the tool centre point must start above the table top (z > 0)");
    if (robot.mode == SceneRobotMode::floating && r.has("urdf"))
      problems_.error(r.line(), "<robot mode=\"floating\"> has no arm: remove urdf or use mode=\"arm\"");
  }

  void read_gripper(const XMLElement& e, SceneGripper& g) {
    XmlElementReader r(e, problems_);
    g.start_opening_m = r.number("start_opening_m", g.start_opening_m, {0.0, 0.5}, "opening between the fingers at the start, m");
    g.max_force_n = r.number("max_force_n", g.max_force_n, {0.01, 200.0}, "force limit of the finger motors, N");
    g.finger_friction = r.number("finger_friction", g.finger_friction, {0.0, 10.0}, "friction coefficient of the finger pads");
  }

  void read_stereo_head(const XMLElement& e, SceneStereoHead& h) {
    XmlElementReader r(e, problems_);
    if (r.has("calibration")) h.calibration = file_path(r, "calibration", r.text("calibration", ""));
    h.backend = r.choice("backend", h.backend, {"auto", "egl-surfaceless", "egl-device", "osmesa"});
    h.render_threads = r.whole("render_threads", h.render_threads, 1, 64, "threads of the software renderer");
    // Multisampling: edges to ~0.1 px (4), or to half a pixel (0) at about half the cost per cycle.
    h.msaa = std::stoi(r.choice("msaa", std::to_string(h.msaa), {"0", "2", "4", "8"}));
    h.noise_sigma = r.number("noise_sigma", h.noise_sigma, {0.0, 100.0}, "Gaussian pixel noise, grey levels");
    h.blur_sigma_px = r.number("blur_sigma_px", h.blur_sigma_px, {0.0, 20.0}, "Gaussian blur, px");
    h.exposure = r.number("exposure", h.exposure, {0.01, 100.0}, "exposure gain");
    h.depth = r.flag("depth", h.depth);
  }

  void read_object(const XMLElement& e, Scene& scene) {
    XmlElementReader r(e, problems_);
    SceneObject o;
    o.line = r.line();
    if (const auto file = r.required_text("file", "the object file, e.g. ../objects/floppy_disk.xml"))
      o.file = file_path(r, "file", *file);
    o.name = r.text("name", "");
    o.xy_m.x() = r.number("x_m", o.xy_m.x(), kWorkspace, "position on the table along X, m");
    o.xy_m.y() = r.number("y_m", o.xy_m.y(), kWorkspace, "position on the table along Y, m");
    o.yaw_rad = r.number("yaw_rad", o.yaw_rad, kAngle, "turn about the vertical, rad");
    o.friction = r.optional_number("friction", {0.0, 10.0}, "friction coefficient, overrides the object file's");
    o.mass_kg = r.optional_number("mass_kg", kPositive, "mass, overrides density times volume, kg");
    o.grey = r.number("grey", o.grey, kUnit, "albedo, 0..1");
    const Eigen::Vector2d from_centre = o.xy_m - scene.table.centre_m;
    if (std::abs(from_centre.x()) > scene.table.size_m.x() / 2 || std::abs(from_centre.y()) > scene.table.size_m.y() / 2)
      problems_.error(r.line(), "<object> at (" + std::to_string(o.xy_m.x()) + ", " + std::to_string(o.xy_m.y()) +
                                    ") m lies off the table top");
    if (!o.name.empty())
      for (const auto& other : scene.objects)
        if (other.name == o.name)
          problems_.error(r.line(), "a second <object> named '" + o.name + "' (the first is on line " +
                                        std::to_string(other.line) + ")");
    scene.objects.push_back(std::move(o));
  }

  void read_variation(const XMLElement& e, SceneVariation& v) {
    XmlElementReader r(e, problems_);
    v.position_m = r.number("position_m", v.position_m, {0.0, 1.0}, "radius of the random shift of each object, m");
    v.yaw_rad = r.number("yaw_rad", v.yaw_rad, {0.0, 4.0}, "half range of the random turn of each object, rad");
    const Eigen::Vector2d distractors = r.interval("distractors", {0, 0}, {0.0, 20.0}, "how many distractor objects, 'min max'");
    v.distractors_min = static_cast<int>(distractors.x());
    v.distractors_max = static_cast<int>(distractors.y());
    if (distractors.x() != std::floor(distractors.x()) || distractors.y() != std::floor(distractors.y()))
      problems_.error(r.line(), "<variation> distractors must be whole numbers");
    v.distractor_clearance_m = r.number("distractor_clearance_m", v.distractor_clearance_m, {0.0, 1.0}, "gap between objects, m");
    v.distractor_area_m.x() = r.number("distractor_area_x_m", v.distractor_area_m.x(), {0.0, 10.0}, "half length of the distractors' area, m");
    v.distractor_area_m.y() = r.number("distractor_area_y_m", v.distractor_area_m.y(), {0.0, 10.0}, "half width of the distractors' area, m");
    v.light_intensity = r.interval("light_intensity", v.light_intensity, {-10.0, 10.0}, "added to the light intensity");
    v.light_tilt_rad = r.interval("light_tilt_rad", v.light_tilt_rad, {0.0, 1.5}, "tilt of the light direction, rad");
    v.texture_contrast = r.interval("texture_contrast", v.texture_contrast, {-1.0, 1.0}, "added to the table's texture contrast");
    v.noise_sigma = r.interval("noise_sigma", v.noise_sigma, {0.0, 100.0}, "added to the camera noise, grey levels");
    v.exposure = r.interval("exposure", v.exposure, {0.01, 100.0}, "multiplies the camera exposure");
    v.friction_scale = r.interval("friction_scale", v.friction_scale, {0.0, 10.0}, "multiplies every object's friction");
    for (const XMLElement* d = e.FirstChildElement("distractor"); d; d = d->NextSiblingElement("distractor")) {
      XmlElementReader dr(*d, problems_);
      if (const auto file = dr.required_text("file", "an object file to draw distractors from"))
        v.distractor_files.push_back(file_path(dr, "file", *file));
    }
    check_children(e, {"distractor"}, problems_);
    if (v.distractors_max > 0 && v.distractor_files.empty())
      problems_.error(r.line(), "<variation> asks for distractors but has no <distractor file=\"...\"/> to draw them from");
  }

  XmlProblems problems_;
  fs::path base_dir_;
};

}  // namespace

bool SceneVariation::any() const {
  return position_m > 0 || yaw_rad > 0 || distractors_max > 0 || light_intensity != Eigen::Vector2d::Zero() ||
         light_tilt_rad != Eigen::Vector2d::Zero() || texture_contrast != Eigen::Vector2d::Zero() ||
         noise_sigma != Eigen::Vector2d::Zero() || exposure != Eigen::Vector2d::Ones() ||
         friction_scale != Eigen::Vector2d::Ones();
}

SceneLoad parse_scene(const std::string& text, const std::string& source_name, const fs::path& base_dir) {
  return SceneReader(source_name, base_dir).read(text);
}

SceneLoad load_scene_file(const fs::path& file) {
  std::error_code ec;
  const bool exists = fs::exists(file, ec);
  std::ifstream in(file, std::ios::binary);
  if (!in || !fs::is_regular_file(file, ec)) {
    SceneLoad out;
    out.errors.push_back(file.string() + ": error: cannot read the scene file (" +
                         (!exists ? std::string("no such file") : fs::is_directory(file, ec) ? "it is a folder" : "not readable") + ")");
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  SceneLoad out = parse_scene(text.str(), file.string(), file.parent_path());
  if (out.scene) out.scene->source = file;
  return out;
}

}  // namespace agarre::sim
