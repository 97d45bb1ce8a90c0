// Benchmarks of the object geometry (sim/geometry, thesis §1.2.1): the convex decomposition and
// the mesh of the whole object library, its collision pieces, the full library load (XML,
// silhouette tracing, decomposition, mesh, mass), and the tracing of one silhouette image.
// Build: an executable of this file linked with agarre::sim_geometry and benchmark::benchmark_main,
// with AGARRE_SIM_OBJECTS_DIR defined as the sim/objects folder (bench/sim/CMakeLists.txt).
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "agarre/sim/collision_pieces.hpp"
#include "agarre/sim/convex_decomposition.hpp"
#include "agarre/sim/extrusion.hpp"
#include "agarre/sim/object_file.hpp"
#include "agarre/sim/silhouette.hpp"

namespace {

using namespace agarre::sim;

const ObjectLibrary& library() {
  static const ObjectLibrary loaded = load_object_library(AGARRE_SIM_OBJECTS_DIR);
  return loaded;
}

// Triangulation, Hertel–Mehlhorn merge and extrusion of every library shape (what the physics
// and the renderer need from a shape), per library.
void BM_DecomposeAndMeshLibrary(benchmark::State& state) {
  const ObjectLibrary& objects = library();
  if (objects.objects.empty()) {
    state.SkipWithError("no object library");
    return;
  }
  std::size_t pieces = 0;
  for (auto _ : state) {
    pieces = 0;
    for (const ObjectModel& object : objects.objects) {
      const std::optional<Triangulation> triangulation = triangulate(object.shape);
      const std::vector<ConvexPiece> convex = merge_into_convex_pieces(*triangulation);
      const TriangleMesh mesh = extrude(object.shape, *triangulation, object.thickness_m);
      pieces += convex.size();
      benchmark::DoNotOptimize(mesh.indices.data());
    }
  }
  state.counters["objects"] = static_cast<double>(objects.objects.size());
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_DecomposeAndMeshLibrary)->Unit(benchmark::kMillisecond);

// The collision pieces (issue 24) of every library shape at the defaults (0.5-2 mm, 32 pieces):
// the five objects over 32 exact pieces are approximated, the others keep theirs.
void BM_CollisionPiecesLibrary(benchmark::State& state) {
  const ObjectLibrary& objects = library();
  if (objects.objects.empty()) {
    state.SkipWithError("no object library");
    return;
  }
  std::vector<std::vector<ConvexPiece>> exact;
  for (const ObjectModel& object : objects.objects) exact.push_back(merge_into_convex_pieces(object.triangulation));
  std::size_t pieces = 0;
  for (auto _ : state) {
    pieces = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) pieces += collision_pieces(objects.objects[i].shape, exact[i]).pieces.size();
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_CollisionPiecesLibrary)->Unit(benchmark::kMillisecond);

// Everything from the files: XML, image reading and tracing, validation, decomposition, collision
// pieces, mesh, mass.
void BM_LoadLibrary(benchmark::State& state) {
  for (auto _ : state) {
    const ObjectLibrary loaded = load_object_library(AGARRE_SIM_OBJECTS_DIR);
    benchmark::DoNotOptimize(loaded.objects.data());
  }
}
BENCHMARK(BM_LoadLibrary)->Unit(benchmark::kMillisecond);

// One MPEG-7 image (already decoded) to a polygon with holes.
void BM_TraceSilhouette(benchmark::State& state) {
  const cv::Mat image =
      cv::imread(AGARRE_SIM_OBJECTS_DIR "/silhouettes/cup-7.png", cv::IMREAD_GRAYSCALE);
  if (image.empty()) {
    state.SkipWithError("silhouettes/cup-7.png not found");
    return;
  }
  SilhouetteOptions options;
  options.longest_side_m = 0.08;
  options.simplify_px = 1.5;
  for (auto _ : state) {
    const SilhouetteShape shape = silhouette_to_polygon(image, options);
    benchmark::DoNotOptimize(shape.shape);
  }
}
BENCHMARK(BM_TraceSilhouette)->Unit(benchmark::kMicrosecond);

}  // namespace
