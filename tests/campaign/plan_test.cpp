// The campaign's mission list, shards and scene files (bench/campaign plan.hpp, scene_writer.hpp).
#include <catch2/catch.hpp>

#include <set>

#include "agarre/campaign/plan.hpp"
#include "agarre/campaign/scene_writer.hpp"

using namespace agarre::campaign;

namespace {
CampaignSpec spec_of(std::vector<std::string> objects, int poses, int variants) {
  CampaignSpec s;
  s.objects = std::move(objects);
  s.poses = poses;
  s.variants = variants;
  s.perturbations = Perturbations{true, true, true, true, true};
  return s;
}
}  // namespace

TEST_CASE("the mission list is objects x poses x variants x methods, the methods of a scene together") {
  const auto missions = plan_missions(spec_of({"toy_fish", "l_shape"}, 2, 3));
  REQUIRE(missions.size() == 2 * 2 * 3 * 3);
  for (std::size_t k = 0; k < missions.size(); ++k) {
    CHECK(missions[k].index == static_cast<int>(k));
    CHECK(missions[k].scene_index == static_cast<int>(k / 3));
    CHECK(missions[k].method == std::vector<std::string>{"thesis", "naive", "antipodal"}[k % 3]);
    // The methods of one scene see the same world.
    CHECK(missions[k].seed == missions[k - k % 3].seed);
    CHECK(missions[k].placement.yaw_rad == missions[k - k % 3].placement.yaw_rad);
  }
  CHECK(missions.front().id() == "toy_fish-p0-v0-thesis");
  CHECK(missions.back().id() == "l_shape-p1-v2-antipodal");
  std::set<std::uint64_t> seeds;
  for (const Mission& m : missions) seeds.insert(m.seed);
  CHECK(seeds.size() == 12);  // one per scene
  for (const Mission& m : missions) {
    CHECK(m.placement.x_m >= 0.42);
    CHECK(m.placement.x_m <= 0.48);
    REQUIRE(m.friction.has_value());
    CHECK(*m.friction >= 0.3);
    CHECK(*m.friction <= 1.2);
  }
}

TEST_CASE("the list is deterministic, and more variants or objects keep the earlier poses") {
  const auto a = plan_missions(spec_of({"toy_fish", "l_shape"}, 2, 1));
  const auto b = plan_missions(spec_of({"toy_fish", "l_shape"}, 2, 1));
  const auto c = plan_missions(spec_of({"l_shape", "toy_fish", "disk_40"}, 2, 4));
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].seed == b[k].seed);
    CHECK(a[k].placement.x_m == b[k].placement.x_m);
  }
  // toy_fish pose 1 variant 0 in both lists
  const auto find = [](const std::vector<Mission>& ms, const std::string& id) {
    for (const Mission& m : ms)
      if (m.id() == id) return m;
    FAIL("no mission " << id);
    return Mission{};
  };
  CHECK(find(a, "toy_fish-p1-v0-naive").placement.yaw_rad == find(c, "toy_fish-p1-v0-naive").placement.yaw_rad);
  CHECK(find(a, "toy_fish-p1-v0-naive").seed == find(c, "toy_fish-p1-v0-naive").seed);
  CHECK(find(a, "toy_fish-p0-v0-naive").placement.yaw_rad != find(a, "toy_fish-p1-v0-naive").placement.yaw_rad);
}

TEST_CASE("shards split the scenes round-robin, cover every mission once and keep a scene's methods together") {
  const auto missions = plan_missions(spec_of({"a", "b", "c", "d", "e"}, 1, 1));
  std::string error;
  std::multiset<int> seen;
  for (int i = 1; i <= 3; ++i) {
    const auto shard = parse_shard(std::to_string(i) + "/3", error);
    REQUIRE(shard);
    const auto part = select_shard(missions, *shard);
    CHECK(part.size() % 3 == 0);
    for (const Mission& m : part) {
      seen.insert(m.index);
      CHECK(m.scene_index % 3 == i - 1);
    }
  }
  CHECK(seen.size() == missions.size());
  CHECK(std::set<int>(seen.begin(), seen.end()).size() == missions.size());
  for (const char* bad : {"0/3", "4/3", "1/0", "x", "1/2/3", "2"}) {
    CHECK_FALSE(parse_shard(bad, error));
    CHECK(error.find("i/n") != std::string::npos);
  }
}

TEST_CASE("perturbation lists are parsed and an unknown word is named") {
  std::string error;
  const auto some = parse_perturbations("friction,lighting", error);
  REQUIRE(some);
  CHECK(some->friction);
  CHECK(some->lighting);
  CHECK_FALSE(some->calibration);
  CHECK(to_string(*some) == "lighting,friction");
  CHECK(to_string(*parse_perturbations("all", error)) == "calibration,lighting,pose,friction,distractors");
  CHECK(to_string(*parse_perturbations("none", error)) == "none");
  CHECK_FALSE(parse_perturbations("friction,lightning", error));
  CHECK(error.find("'lightning'") != std::string::npos);
}

TEST_CASE("a scene carries the placement, the friction and the chosen variation only") {
  CampaignSpec spec = spec_of({"toy_fish"}, 1, 1);
  const Mission m = plan_missions(spec).front();
  SceneSetup setup;
  setup.objects_dir = "/lib";
  const std::string all = scene_xml(m, spec.perturbations, setup);
  CHECK(all.find("seed=\"" + std::to_string(m.seed) + "\"") != std::string::npos);
  CHECK(all.find("<object file=\"/lib/toy_fish.xml\"") != std::string::npos);
  CHECK(all.find("friction=\"") != std::string::npos);
  CHECK(all.find("light_intensity=") != std::string::npos);
  CHECK(all.find("<distractor file=\"/lib/disk_40.xml\"/>") != std::string::npos);
  // Objects from another folder (--objects-dir) still take their distractors from the library.
  SceneSetup elsewhere = setup;
  elsewhere.objects_dir = "/silhouettes";
  elsewhere.distractors_dir = "/lib";
  const std::string other = scene_xml(m, spec.perturbations, elsewhere);
  CHECK(other.find("<object file=\"/silhouettes/toy_fish.xml\"") != std::string::npos);
  CHECK(other.find("<distractor file=\"/lib/disk_40.xml\"/>") != std::string::npos);
  CHECK(other.find("/silhouettes/disk_40") == std::string::npos);
  // The arm by default (issue 24), the floating gripper on request, each from its own start.
  CHECK(all.find("<robot mode=\"arm\" start_tcp_m=\"0.45 0 0.35\"/>") != std::string::npos);
  SceneSetup floating = setup;
  floating.robot_mode = "floating";
  CHECK(scene_xml(m, spec.perturbations, floating).find("<robot mode=\"floating\" start_tcp_m=\"0.45 0 0.30\"/>") != std::string::npos);
  // The renderer keeps the true head: the scene names no calibration.
  CHECK(all.find("calibration=") == std::string::npos);
  Perturbations none;
  Mission plain = m;
  plain.friction.reset();
  const std::string bare = scene_xml(plain, none, setup);
  CHECK(bare.find("<variation") == std::string::npos);
  const std::string object_line = bare.substr(bare.find("<object"), bare.find('\n', bare.find("<object")) - bare.find("<object"));
  CHECK(object_line.find("friction") == std::string::npos);
}

TEST_CASE("the rough calibration differs from the simulated head by bounded amounts, per seed") {
  Mission m;
  m.seed = 42;
  const std::string a = rough_calibration_xml(m);
  CHECK(a == rough_calibration_xml(m));
  m.seed = 43;
  CHECK(a != rough_calibration_xml(m));
  CHECK(a.find("<camera name=\"left\">") != std::string::npos);
  CHECK(a.find("<camera name=\"right\">") != std::string::npos);
  const auto value = [&a](const std::string& key, std::size_t from) {
    const auto at = a.find(key + "=\"", from);
    REQUIRE(at != std::string::npos);
    return std::stod(a.substr(at + key.size() + 2));
  };
  const double f = value("f_m", 0);
  CHECK(f != 0.004);
  CHECK(std::abs(f / 0.004 - 1.0) <= 0.03);
  CHECK(std::abs(value("u0_px", 0) - 319.5) <= 4.0);
  CHECK(std::abs(value("tx_m", 0) - 0.03) <= 0.003);
  CHECK(std::abs(value("baseline_m", 0) - 0.06) <= 0.006);
}
